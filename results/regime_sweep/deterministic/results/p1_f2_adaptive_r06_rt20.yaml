mission: problem_1
approach: adaptive
seed: 112006
makespan_ticks: 429
tick_s: 1.0
failures:
  - {agent: agent_7, tick: 121, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_3, tick: 263, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 259}
  task_1: {agent: agent_0, tick: 296}
  task_2: {agent: agent_9, tick: 167}
  task_3: {agent: agent_4, tick: 121}
  task_4: {agent: agent_6, tick: 35}
  task_5: {agent: agent_0, tick: 107}
  task_6: {agent: agent_5, tick: 70}
  task_7: {agent: agent_6, tick: 117}
  task_8: {agent: agent_2, tick: 108}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_6, tick: 428}
  task_11: {agent: agent_5, tick: 166}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_6, tick: 370}
  task_14: {agent: agent_6, tick: 401}
  task_15: {agent: agent_8, tick: 222}
  task_16: {agent: agent_3, tick: 89}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_8, tick: 82}
  task_19: {agent: agent_8, tick: 424}
  task_20: {agent: agent_9, tick: 349}
  task_21: {agent: agent_5, tick: 368}
  task_22: {agent: agent_3, tick: 244}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_6, tick: 203}
  task_25: {agent: agent_3, tick: 173}
  task_26: {agent: agent_4, tick: 356}
  task_27: {agent: agent_2, tick: 375}
  task_28: {agent: agent_1, tick: 406}
  task_29: {agent: agent_1, tick: 111}
  task_30: {agent: agent_0, tick: 403}
  task_31: {agent: agent_3, tick: 46}
  task_32: {agent: agent_0, tick: 374}
  task_33: {agent: agent_5, tick: 414}
  task_34: {agent: agent_2, tick: 320}
  task_35: {agent: agent_6, tick: 165}
  task_36: {agent: agent_1, tick: 229}
  task_37: {agent: agent_1, tick: 341}
  task_38: {agent: agent_4, tick: 215}
  task_39: {agent: agent_9, tick: 250}
  task_40: {agent: agent_2, tick: 207}
  task_41: {agent: agent_2, tick: 419}
  task_42: {agent: agent_0, tick: 182}
  task_43: {agent: agent_8, tick: 334}
  task_44: {agent: agent_5, tick: 242}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_5, tick: 317}
  task_47: {agent: agent_0, tick: 64}
  task_48: {agent: agent_0, tick: 245}
  task_49: {agent: agent_5, tick: 199}
wall_time_s: 0.315930748
