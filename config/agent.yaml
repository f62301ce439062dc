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
# Wall seconds between two heartbeats (topic `heartbeat`, from the agent's main spinner), > 0;
# keep it well under environment/agent_timeout_s. Default: 0.5.
heartbeat_period_s: 0.5
# A re-plan request that fails (the planner is down, e.g. respawning) or whose plan does not come
# within replan_timeout_s is sent again, at most replan_retries more times, waiting replan_retry_s
# before the first retry and twice as long before each next one (1 + 2 + 4 + 8 + 16 = 31 s in all
# by default). After the last one the requester releases the planner lock and the environment ends
# the mission with `aborted` in the result. Defaults: 5, 1.0 [s], 60.0 [s, wall].
replan_retries: 5
replan_retry_s: 1.0
replan_timeout_s: 60.0
