# The lookahead strategy at the planner's full budget (docs/research.md, "Adaptive against the oracle").
agent:
  replan_strategy: lookahead
  strategy_lookahead_share: 1.0
