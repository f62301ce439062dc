# Overlay for test/navigation.test setting replan: the navigation overlay's agent keys, and a
# planner that takes 1 wall second (10 ticks at time_scale 10) for every plan, so the agents hear of
# the planner's lock well before the plan arrives: the test can then tell a goal cancelled for the
# re-plan from one merely replaced by the new plan's.
agent:
  pose_timeout_s: 2.0
planner:
  mode: enhanced
  generations: 100000000
  time_limit_s: 1.0
