mission: problem_1
approach: planner
seed: 111015
makespan_ticks: 418
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 85, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 362}
  task_1: {agent: agent_5, tick: 290}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_4, tick: 388}
  task_4: {agent: agent_1, tick: 413}
  task_5: {agent: agent_0, tick: 310}
  task_6: {agent: agent_6, tick: 330}
  task_7: {agent: agent_0, tick: 231}
  task_8: {agent: agent_5, tick: 268}
  task_9: {agent: agent_3, tick: 192}
  task_10: {agent: agent_5, tick: 414}
  task_11: {agent: agent_3, tick: 81}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_8, tick: 330}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_3, tick: 409}
  task_17: {agent: agent_9, tick: 362}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_8, tick: 257}
  task_20: {agent: agent_0, tick: 74}
  task_21: {agent: agent_6, tick: 234}
  task_22: {agent: agent_6, tick: 409}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_5, tick: 358}
  task_25: {agent: agent_8, tick: 360}
  task_26: {agent: agent_5, tick: 212}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 206}
  task_29: {agent: agent_1, tick: 370}
  task_30: {agent: agent_6, tick: 280}
  task_31: {agent: agent_3, tick: 324}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 175}
  task_34: {agent: agent_3, tick: 275}
  task_35: {agent: agent_2, tick: 84}
  task_36: {agent: agent_1, tick: 183}
  task_37: {agent: agent_4, tick: 273}
  task_38: {agent: agent_1, tick: 305}
  task_39: {agent: agent_0, tick: 417}
  task_40: {agent: agent_9, tick: 417}
  task_41: {agent: agent_3, tick: 368}
  task_42: {agent: agent_9, tick: 201}
  task_43: {agent: agent_7, tick: 351}
  task_44: {agent: agent_7, tick: 272}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_7, tick: 210}
  task_47: {agent: agent_9, tick: 250}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_7, tick: 409}
wall_time_s: 0.208675953
