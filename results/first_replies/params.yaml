# Sensitivity run: the paper's "first replies" rule (agent reply_policy: first) instead of
# waiting for every live agent, everything else as in results/paper_grid.
agent:
  reply_policy: first
