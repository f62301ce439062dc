# Enhanced mode's makespans on five min-max mTSP instances (benchmarks/mtsp/) at a fixed budget:
# 10 x generations iterations, no time limit, the seed given. Written by
# test_enhanced_quality.py --record; the test fails when a run ends above its makespan here.
cases:
- {instance: eil51, m: 3, generations: 5000, seed: 1, best_known: 159.57, makespan: 165.1316043306577}
- {instance: berlin52, m: 3, generations: 5000, seed: 1, best_known: 3069.59, makespan: 3149.8169296527694}
- {instance: eil76, m: 2, generations: 5000, seed: 1, best_known: 280.85, makespan: 282.2108949939969}
- {instance: ch150, m: 5, generations: 5000, seed: 1, best_known: 1741.13, makespan: 1742.2371498094494}
- {instance: kroA200, m: 5, generations: 5000, seed: 1, best_known: 7412.12, makespan: 7419.923666024254}
