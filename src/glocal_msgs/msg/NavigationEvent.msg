# Agent -> environment (motion: navigation, docs/robots.md): what the robot's navigation did that
# the mission must repair.
string agent                 # the robot's agent
uint32 tick                  # the tick in which the agent found it [ticks]
string kind                  # "blocked": its goal at `task` was aborted or rejected — the robot
                             #   dropped the task and stays; the others negotiate it |
                             # "robot": the robot failed (agent/goal_failures goals in a row
                             #   failed, or its tf pose stopped updating for agent/pose_timeout_s)
string task                  # blocked: the task
string why                   # the navigation's words (the action's status text), for the log
