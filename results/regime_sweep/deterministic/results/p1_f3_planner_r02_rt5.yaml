mission: problem_1
approach: planner
seed: 113002
makespan_ticks: 488
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 93, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 305, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 397, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 150}
  task_1: {agent: agent_0, tick: 27}
  task_2: {agent: agent_6, tick: 177}
  task_3: {agent: agent_4, tick: 484}
  task_4: {agent: agent_4, tick: 38}
  task_5: {agent: agent_6, tick: 487}
  task_6: {agent: agent_5, tick: 93}
  task_7: {agent: agent_4, tick: 240}
  task_8: {agent: agent_6, tick: 141}
  task_9: {agent: agent_3, tick: 143}
  task_10: {agent: agent_3, tick: 380}
  task_11: {agent: agent_3, tick: 40}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_2, tick: 224}
  task_14: {agent: agent_7, tick: 422}
  task_15: {agent: agent_7, tick: 227}
  task_16: {agent: agent_3, tick: 297}
  task_17: {agent: agent_9, tick: 443}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_8, tick: 261}
  task_20: {agent: agent_9, tick: 271}
  task_21: {agent: agent_6, tick: 444}
  task_22: {agent: agent_2, tick: 181}
  task_23: {agent: agent_2, tick: 469}
  task_24: {agent: agent_8, tick: 190}
  task_25: {agent: agent_3, tick: 348}
  task_26: {agent: agent_4, tick: 153}
  task_27: {agent: agent_2, tick: 358}
  task_28: {agent: agent_0, tick: 304}
  task_29: {agent: agent_1, tick: 231}
  task_30: {agent: agent_0, tick: 352}
  task_31: {agent: agent_3, tick: 226}
  task_32: {agent: agent_6, tick: 239}
  task_33: {agent: agent_6, tick: 356}
  task_34: {agent: agent_3, tick: 273}
  task_35: {agent: agent_5, tick: 59}
  task_36: {agent: agent_4, tick: 293}
  task_37: {agent: agent_1, tick: 152}
  task_38: {agent: agent_0, tick: 206}
  task_39: {agent: agent_9, tick: 189}
  task_40: {agent: agent_9, tick: 356}
  task_41: {agent: agent_2, tick: 437}
  task_42: {agent: agent_6, tick: 42}
  task_43: {agent: agent_7, tick: 149}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 433}
  task_46: {agent: agent_7, tick: 292}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 90}
  task_49: {agent: agent_3, tick: 182}
wall_time_s: 0.319741327
