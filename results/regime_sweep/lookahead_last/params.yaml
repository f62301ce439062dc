# Told the failures of the run (a bound): the latency rule while more failures are to come, the lookahead at the last one (docs/research.md, "Adaptive against the oracle").
agent:
  replan_strategy: lookahead_last
  strategy_lookahead_share: 1.0
