mission: problem_1
approach: planner
seed: 111015
makespan_ticks: 360
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 85, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 304}
  task_1: {agent: agent_5, tick: 232}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_4, tick: 330}
  task_4: {agent: agent_1, tick: 355}
  task_5: {agent: agent_0, tick: 252}
  task_6: {agent: agent_6, tick: 256}
  task_7: {agent: agent_0, tick: 173}
  task_8: {agent: agent_5, tick: 210}
  task_9: {agent: agent_3, tick: 134}
  task_10: {agent: agent_5, tick: 356}
  task_11: {agent: agent_3, tick: 81}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_8, tick: 272}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_3, tick: 351}
  task_17: {agent: agent_9, tick: 304}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_8, tick: 199}
  task_20: {agent: agent_0, tick: 74}
  task_21: {agent: agent_6, tick: 160}
  task_22: {agent: agent_6, tick: 335}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_5, tick: 300}
  task_25: {agent: agent_8, tick: 302}
  task_26: {agent: agent_5, tick: 154}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 148}
  task_29: {agent: agent_1, tick: 312}
  task_30: {agent: agent_6, tick: 206}
  task_31: {agent: agent_3, tick: 266}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 102}
  task_34: {agent: agent_3, tick: 217}
  task_35: {agent: agent_2, tick: 84}
  task_36: {agent: agent_1, tick: 125}
  task_37: {agent: agent_4, tick: 215}
  task_38: {agent: agent_1, tick: 247}
  task_39: {agent: agent_0, tick: 359}
  task_40: {agent: agent_9, tick: 359}
  task_41: {agent: agent_3, tick: 310}
  task_42: {agent: agent_9, tick: 143}
  task_43: {agent: agent_7, tick: 293}
  task_44: {agent: agent_7, tick: 214}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_7, tick: 152}
  task_47: {agent: agent_9, tick: 192}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_7, tick: 351}
wall_time_s: 0.175289684
