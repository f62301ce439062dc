mission: problem_1
approach: planner
seed: 111007
makespan_ticks: 381
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 81, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 168}
  task_1: {agent: agent_0, tick: 149}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_4, tick: 370}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_4, tick: 160}
  task_6: {agent: agent_3, tick: 198}
  task_7: {agent: agent_1, tick: 300}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 240}
  task_10: {agent: agent_5, tick: 375}
  task_11: {agent: agent_6, tick: 333}
  task_12: {agent: agent_3, tick: 260}
  task_13: {agent: agent_1, tick: 353}
  task_14: {agent: agent_8, tick: 380}
  task_15: {agent: agent_7, tick: 361}
  task_16: {agent: agent_7, tick: 249}
  task_17: {agent: agent_6, tick: 380}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_5, tick: 259}
  task_20: {agent: agent_9, tick: 282}
  task_21: {agent: agent_6, tick: 171}
  task_22: {agent: agent_5, tick: 354}
  task_23: {agent: agent_0, tick: 376}
  task_24: {agent: agent_8, tick: 162}
  task_25: {agent: agent_8, tick: 343}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_0, tick: 245}
  task_29: {agent: agent_4, tick: 288}
  task_30: {agent: agent_0, tick: 179}
  task_31: {agent: agent_6, tick: 314}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 218}
  task_34: {agent: agent_2, tick: 323}
  task_35: {agent: agent_2, tick: 197}
  task_36: {agent: agent_0, tick: 313}
  task_37: {agent: agent_2, tick: 263}
  task_38: {agent: agent_1, tick: 196}
  task_39: {agent: agent_9, tick: 200}
  task_40: {agent: agent_0, tick: 285}
  task_41: {agent: agent_2, tick: 379}
  task_42: {agent: agent_9, tick: 332}
  task_43: {agent: agent_7, tick: 191}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_3, tick: 307}
  task_46: {agent: agent_3, tick: 370}
  task_47: {agent: agent_9, tick: 380}
  task_48: {agent: agent_4, tick: 234}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.173483839
