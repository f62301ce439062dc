# Parameters of the GA planner (paper section VI.B). Read by `glocal_plan` (override with its
# flags) and by the planner node. Every key is required; unknown keys are rejected.

# Algorithm variant. Default: paper.
#   paper:    the paper's GA (mutation only), every key below applies.
#   enhanced: not the paper's: ruin-and-recreate search on the min-max objective with 2-opt
#             (glocal_planner/enhanced_planner.h); runs 10 x generations iterations, or until
#             time_limit_s when that is > 0; population, mutation_probability, elitism and
#             tournament_size do not apply.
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
