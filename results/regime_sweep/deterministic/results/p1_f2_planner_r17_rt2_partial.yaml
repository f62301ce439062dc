mission: problem_1
approach: planner
seed: 112017
makespan_ticks: 373
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 81, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 135, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 134}
  task_1: {agent: agent_2, tick: 117}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_2, tick: 210}
  task_4: {agent: agent_0, tick: 187}
  task_5: {agent: agent_2, tick: 359}
  task_6: {agent: agent_6, tick: 191}
  task_7: {agent: agent_4, tick: 369}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_5, tick: 355}
  task_10: {agent: agent_3, tick: 321}
  task_11: {agent: agent_8, tick: 243}
  task_12: {agent: agent_5, tick: 130}
  task_13: {agent: agent_0, tick: 264}
  task_14: {agent: agent_8, tick: 326}
  task_15: {agent: agent_5, tick: 234}
  task_16: {agent: agent_6, tick: 116}
  task_17: {agent: agent_0, tick: 370}
  task_18: {agent: agent_5, tick: 294}
  task_19: {agent: agent_7, tick: 370}
  task_20: {agent: agent_9, tick: 120}
  task_21: {agent: agent_6, tick: 297}
  task_22: {agent: agent_3, tick: 299}
  task_23: {agent: agent_4, tick: 215}
  task_24: {agent: agent_8, tick: 144}
  task_25: {agent: agent_3, tick: 355}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 164}
  task_28: {agent: agent_4, tick: 277}
  task_29: {agent: agent_5, tick: 315}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_3, tick: 114}
  task_32: {agent: agent_9, tick: 239}
  task_33: {agent: agent_6, tick: 372}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_3, tick: 221}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 147}
  task_39: {agent: agent_9, tick: 331}
  task_40: {agent: agent_0, tick: 286}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_2, tick: 326}
  task_43: {agent: agent_8, tick: 88}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 291}
  task_46: {agent: agent_7, tick: 213}
  task_47: {agent: agent_6, tick: 326}
  task_48: {agent: agent_2, tick: 285}
  task_49: {agent: agent_8, tick: 221}
wall_time_s: 0.835021393
