mission: problem_1
approach: planner
seed: 113002
makespan_ticks: 503
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 93, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 310, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 407, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 155}
  task_1: {agent: agent_0, tick: 27}
  task_2: {agent: agent_6, tick: 182}
  task_3: {agent: agent_4, tick: 499}
  task_4: {agent: agent_4, tick: 38}
  task_5: {agent: agent_6, tick: 502}
  task_6: {agent: agent_5, tick: 93}
  task_7: {agent: agent_4, tick: 245}
  task_8: {agent: agent_6, tick: 146}
  task_9: {agent: agent_3, tick: 148}
  task_10: {agent: agent_3, tick: 390}
  task_11: {agent: agent_3, tick: 40}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_2, tick: 229}
  task_14: {agent: agent_7, tick: 437}
  task_15: {agent: agent_7, tick: 232}
  task_16: {agent: agent_3, tick: 302}
  task_17: {agent: agent_9, tick: 458}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_8, tick: 266}
  task_20: {agent: agent_9, tick: 276}
  task_21: {agent: agent_6, tick: 459}
  task_22: {agent: agent_2, tick: 186}
  task_23: {agent: agent_2, tick: 484}
  task_24: {agent: agent_8, tick: 195}
  task_25: {agent: agent_3, tick: 358}
  task_26: {agent: agent_4, tick: 158}
  task_27: {agent: agent_2, tick: 368}
  task_28: {agent: agent_0, tick: 309}
  task_29: {agent: agent_1, tick: 236}
  task_30: {agent: agent_0, tick: 362}
  task_31: {agent: agent_3, tick: 231}
  task_32: {agent: agent_6, tick: 244}
  task_33: {agent: agent_6, tick: 366}
  task_34: {agent: agent_3, tick: 278}
  task_35: {agent: agent_5, tick: 59}
  task_36: {agent: agent_4, tick: 298}
  task_37: {agent: agent_1, tick: 157}
  task_38: {agent: agent_0, tick: 211}
  task_39: {agent: agent_9, tick: 194}
  task_40: {agent: agent_9, tick: 366}
  task_41: {agent: agent_2, tick: 452}
  task_42: {agent: agent_6, tick: 42}
  task_43: {agent: agent_7, tick: 154}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 448}
  task_46: {agent: agent_7, tick: 297}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 90}
  task_49: {agent: agent_3, tick: 187}
wall_time_s: 0.314272303
