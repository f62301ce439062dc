# Enhanced mode's makespans on six min-max mTSP cases (benchmarks/mtsp/) at a fixed budget:
# 10 x generations iterations, no time limit, the seed given. Written by
# test_enhanced_quality.py --record; the test fails when a run ends above its makespan here.
cases:
- {instance: eil51, m: 3, generations: 20000, seed: 1, best_known: 159.57, makespan: 159.57150861783992}
- {instance: berlin52, m: 3, generations: 30000, seed: 1, best_known: 3069.59, makespan: 3069.585694931948}
- {instance: eil76, m: 2, generations: 20000, seed: 1, best_known: 280.85, makespan: 280.853940891332}
- {instance: ch150, m: 5, generations: 10000, seed: 1, best_known: 1741.13, makespan: 1741.1301154995213}
- {instance: kroA200, m: 5, generations: 10000, seed: 1, best_known: 7412.12, makespan: 7412.123132975211}
- {instance: mtsp100, m: 5, generations: 10000, seed: 1, best_known: 6765.73, makespan: 6767.016708439991}
