# Parameters shared by every agent node (namespace `agent`).

# How a negotiator waits for willingness replies. Default: all.
#   all:   until every live agent has replied (or t_w passed): deterministic.
#   first: the paper's rule, stop at the first check that finds any reply: racy, results vary
#          from run to run with message timing.
#   first_seeded: the paper's rule on a reproducible model of the race: every reply is awaited,
#          then each gets a seeded arrival delay, uniform in [0, seeded_reply_delay_s), drawn from
#          the run seed, the tick, the task and the responder; the negotiator checks every
#          seeded_check_s and keeps the replies that had arrived at the first check finding any
#          (its own willingness counts as one of them, with its own delay: so the outcome does not
#          depend on which survivor negotiates the task). Deterministic, the same through ROS and
#          glocal_sim.
reply_policy: all
# t_w, the longest wait for replies to one help request [s, wall clock], > 0. Default: 5.0 (paper).
reply_timeout_s: 5.0
# first_seeded's model (model seconds: nobody waits them) [s], > 0. Defaults: 0.01 and 0.005:
# the first check finds 4.5 of 9 replies on average, and local repair succeeds for 47-87 % of
# the failures in results/regime_sweep/paper_regime_60 (73-87 % on problems 1-2, 47-56 % on
# problem 3), against the paper's 67-88 % (docs/research.md).
seeded_reply_delay_s: 0.01
seeded_check_s: 0.005
# w_i(t), every agent's general disposition to help, in [-1, 1] (eq. 4 adds the task utility to
# it; replies with negative willingness are ignored). The paper keeps it at 0. Default: 0.0.
willingness: 0.0
# Per-agent overrides of `willingness`, e.g. {agent_3: -0.5}. Default: none.
willingness_by_agent: {}
# Wall seconds between two heartbeats (topic `heartbeat`, from the agent's main spinner), > 0;
# keep it well under environment/agent_timeout_s. Default: 0.5.
heartbeat_period_s: 0.5
# Wall seconds after which a help request still missing replies goes again, > 0 (a relay that
# died and respawned lost it, or the replies; under message loss, system resend_s applies
# instead). A responder answers each copy; the negotiator keeps one reply per responder.
# Default: 1.0.
help_resend_s: 1.0
# A re-plan request that fails (the planner is down, e.g. respawning) or whose plan does not come
# within replan_timeout_s is sent again, at most replan_retries more times, waiting replan_retry_s
# before the first retry and twice as long before each next one (1 + 2 + 4 + 8 + 16 = 31 s in all
# by default). After the last one the requester releases the planner lock and the environment ends
# the mission with `aborted` in the result. Defaults: 5, 1.0 [s], 60.0 [s, wall].
replan_retries: 5
replan_retry_s: 1.0
replan_timeout_s: 60.0
# approach adaptive: the rule that decides, when a failure is announced, whether the survivors
# repair it locally or call the planner at once (docs/design.md §11). Every survivor takes the same
# decision from the same world state, predicting the local round's outcome. A local round that
# fails still calls the planner (the paper's fallback). Default: latency.
#   paper:      always repair locally (= approach glocal).
#   task_count: call the planner when the failure leaves more than strategy_max_tasks tasks.
#   makespan:   repair locally while the predicted makespan after the local repair is at most
#               (1 + strategy_max_degradation) x the current plan's (before the failure).
#   latency:    repair locally unless an estimate of the planner's result plus the re-plan's
#               cost (replan_ticks in the deterministic model, expected_replan_ticks in the
#               real-time one) beats the predicted local makespan.
#   lookahead:  the same rule with the planner's result predicted by running the planner's own GA
#               (planner/ parameters, strategy_lookahead_share of its generations, a seed of the
#               failure tick's) on the state the failure leaves. Costs every survivor that GA run
#               at each failure; needs planner/time_limit_s 0 (a time-limited search would differ
#               from agent to agent) and time: lockstep (in wall time agents could predict from
#               different world states).
#   lookahead_last: a bound for the study, told environment/failures (which no team observes):
#               latency while more failures are to come, lookahead at the last one.
replan_strategy: latency
# task_count's threshold [tasks], >= 0. Default: 3.
strategy_max_tasks: 3
# makespan's threshold, a fraction >= 0 (0.1 = 10 %). Default: 0.1.
strategy_max_degradation: 0.1
# latency in the real-time model: the expected cost of a re-plan [ticks], >= 0 (the agents idle
# while the GA runs: its wall time x clock/max_rate_hz). Default: 5.
expected_replan_ticks: 5
# latency: the planner's result is estimated as this factor times the current plan's remaining
# makespan spread evenly over the agents left (current x live before / live after; a partial
# failure: current), > 0. Default: 1.25, calibrated on seeds apart from the sweep's (docs/research.md:
# the GA's mid-mission re-plans come out about that much worse than the
# even spread).
strategy_planner_factor: 1.25
# lookahead: the share of planner/generations the survivors' GA runs (population and the other
# planner keys unchanged), in (0, 1]. Default: 1.0 (the planner's full budget: what a strategy
# that predicts the planner from the failure tick's state can reach; docs/research.md).
strategy_lookahead_share: 1.0
# lookahead: the seed of the survivors' GA. Default: own.
#   own:     from the run's planner seed and the failure tick: an independent draw of the
#            planner's search (what a team could deploy).
#   planner: the id the planner's next plan will have: the prediction is the very plan the planner
#            would make from the failure tick's state (a bound for the study, docs/research.md).
strategy_lookahead_seed: own
# Where a task won in a negotiation joins the winner's route. Default: cheapest.
#   cheapest: where it lengthens the route least (never before a task whose work has begun).
#   append:   at the end of the route (an ablation of the insertion rule, docs/research.md).
won_task_insertion: cheapest
# What a willingness reply's utility 1/d is computed from during a negotiation round. Default:
# snapshot.
#   snapshot: the responder's position and route at the failure notice: every reply of the round
#             comes from the failure tick's world state (approach adaptive predicts the round
#             from it, and requires this).
#   live:     the same plus the tasks the responder has won earlier in the round (an ablation,
#             docs/research.md): the outcome then depends on the order in which the round's
#             negotiations end, which through ROS varies from run to run (glocal_sim runs them
#             one after another, in the order of the failed agent's pending tasks).
reply_state: snapshot
# motion: navigation (docs/robots.md). Goals of the robot's navigation aborted or rejected in a
# row (each makes its task unreachable for the robot) after which the robot counts as failed,
# >= 1. Default: 3.
goal_failures: 3
# motion: navigation: wall seconds without a new tf pose of the robot while it has a goal, after
# which the robot counts as failed, > 0. Default: 5.0.
pose_timeout_s: 5.0
