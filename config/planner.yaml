# Parameters of the GA planner (paper section VI.B). Read by `glocal_plan` (override with its
# flags) and by the planner node. Every key is required; unknown keys are rejected.

# Algorithm variant. paper = the paper's GA (mutation only). Default: paper.
mode: paper
# Individuals per generation. Default: 500 (paper).
population: 500
# Generations per plan (an upper bound when time_limit_s > 0). Default: 5000 (paper).
generations: 5000
# Probability that an offspring is mutated, in [0, 1]. Default: 0.1 (paper).
mutation_probability: 0.1
# Fraction of the population carried over unchanged (best first), in [0, 1). Default: 0.05 (paper).
elitism: 0.05
# Tournament size for choosing the non-elite parents (the paper does not say; 2 = binary
# tournament, the mildest selection pressure). Default: 2.
tournament_size: 2
# Seed of the planner's RNG; the same seed gives the same plan. Default: 1.
seed: 1
# Wall-clock cap per plan in seconds; 0 = no cap (run all generations). Default: 0.
time_limit_s: 0.0
