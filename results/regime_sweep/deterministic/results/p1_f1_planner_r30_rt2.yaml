mission: problem_1
approach: planner
seed: 111030
makespan_ticks: 371
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 153, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 368}
  task_1: {agent: agent_0, tick: 90}
  task_2: {agent: agent_0, tick: 123}
  task_3: {agent: agent_0, tick: 339}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_3, tick: 114}
  task_6: {agent: agent_3, tick: 368}
  task_7: {agent: agent_1, tick: 258}
  task_8: {agent: agent_3, tick: 213}
  task_9: {agent: agent_7, tick: 322}
  task_10: {agent: agent_2, tick: 120}
  task_11: {agent: agent_5, tick: 113}
  task_12: {agent: agent_3, tick: 262}
  task_13: {agent: agent_1, tick: 360}
  task_14: {agent: agent_7, tick: 150}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_6, tick: 370}
  task_17: {agent: agent_9, tick: 360}
  task_18: {agent: agent_7, tick: 369}
  task_19: {agent: agent_8, tick: 226}
  task_20: {agent: agent_6, tick: 78}
  task_21: {agent: agent_2, tick: 349}
  task_22: {agent: agent_2, tick: 98}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_3, tick: 314}
  task_25: {agent: agent_7, tick: 184}
  task_26: {agent: agent_1, tick: 133}
  task_27: {agent: agent_6, tick: 309}
  task_28: {agent: agent_4, tick: 102}
  task_29: {agent: agent_0, tick: 192}
  task_30: {agent: agent_9, tick: 146}
  task_31: {agent: agent_5, tick: 94}
  task_32: {agent: agent_0, tick: 262}
  task_33: {agent: agent_2, tick: 291}
  task_34: {agent: agent_6, tick: 346}
  task_35: {agent: agent_3, tick: 333}
  task_36: {agent: agent_1, tick: 312}
  task_37: {agent: agent_4, tick: 213}
  task_38: {agent: agent_4, tick: 323}
  task_39: {agent: agent_9, tick: 224}
  task_40: {agent: agent_2, tick: 176}
  task_41: {agent: agent_6, tick: 261}
  task_42: {agent: agent_9, tick: 111}
  task_43: {agent: agent_8, tick: 112}
  task_44: {agent: agent_7, tick: 289}
  task_45: {agent: agent_8, tick: 286}
  task_46: {agent: agent_6, tick: 133}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.180305782
