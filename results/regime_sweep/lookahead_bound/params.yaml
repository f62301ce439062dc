# The lookahead strategy with the planner's own seed: it predicts the very plan the planner would make (a bound, docs/research.md, "Adaptive against the oracle").
agent:
  replan_strategy: lookahead
  strategy_lookahead_share: 1.0
  strategy_lookahead_seed: planner
