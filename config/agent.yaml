# Parameters shared by every agent node (namespace `agent`).

# How a negotiator waits for willingness replies. Default: all.
#   all:   until every live agent has replied (or t_w passed): deterministic.
#   first: the paper's rule, stop at the first check that finds any reply: racy, results vary
#          from run to run with message timing.
reply_policy: all
# t_w, the longest wait for replies to one help request [s, wall clock], > 0. Default: 5.0 (paper).
reply_timeout_s: 5.0
# w_i(t), every agent's general disposition to help, in [-1, 1] (eq. 4 adds the task utility to
# it; replies with negative willingness are ignored). The paper keeps it at 0. Default: 0.0.
willingness: 0.0
# Per-agent overrides of `willingness`, e.g. {agent_3: -0.5}. Default: none.
willingness_by_agent: {}
