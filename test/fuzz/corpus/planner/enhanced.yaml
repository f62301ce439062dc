mode: enhanced
population: 10
generations: 3
mutation_probability: 1.0
elitism: 0.0
tournament_size: 1
seed: 0
time_limit_s: 0.5
