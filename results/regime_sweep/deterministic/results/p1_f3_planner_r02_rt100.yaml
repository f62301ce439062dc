mission: problem_1
approach: planner
seed: 113002
makespan_ticks: 773
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 93, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 400, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 587, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 245}
  task_1: {agent: agent_0, tick: 27}
  task_2: {agent: agent_6, tick: 272}
  task_3: {agent: agent_4, tick: 769}
  task_4: {agent: agent_4, tick: 38}
  task_5: {agent: agent_6, tick: 772}
  task_6: {agent: agent_5, tick: 93}
  task_7: {agent: agent_4, tick: 335}
  task_8: {agent: agent_6, tick: 236}
  task_9: {agent: agent_3, tick: 238}
  task_10: {agent: agent_3, tick: 570}
  task_11: {agent: agent_3, tick: 40}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_2, tick: 319}
  task_14: {agent: agent_7, tick: 707}
  task_15: {agent: agent_7, tick: 322}
  task_16: {agent: agent_3, tick: 392}
  task_17: {agent: agent_9, tick: 728}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_8, tick: 356}
  task_20: {agent: agent_9, tick: 366}
  task_21: {agent: agent_6, tick: 729}
  task_22: {agent: agent_2, tick: 276}
  task_23: {agent: agent_2, tick: 754}
  task_24: {agent: agent_8, tick: 285}
  task_25: {agent: agent_3, tick: 538}
  task_26: {agent: agent_4, tick: 248}
  task_27: {agent: agent_2, tick: 548}
  task_28: {agent: agent_0, tick: 399}
  task_29: {agent: agent_1, tick: 326}
  task_30: {agent: agent_0, tick: 542}
  task_31: {agent: agent_3, tick: 321}
  task_32: {agent: agent_6, tick: 334}
  task_33: {agent: agent_6, tick: 546}
  task_34: {agent: agent_3, tick: 368}
  task_35: {agent: agent_5, tick: 59}
  task_36: {agent: agent_4, tick: 388}
  task_37: {agent: agent_1, tick: 247}
  task_38: {agent: agent_0, tick: 301}
  task_39: {agent: agent_9, tick: 284}
  task_40: {agent: agent_9, tick: 546}
  task_41: {agent: agent_2, tick: 722}
  task_42: {agent: agent_6, tick: 42}
  task_43: {agent: agent_7, tick: 244}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 718}
  task_46: {agent: agent_7, tick: 387}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 90}
  task_49: {agent: agent_3, tick: 277}
wall_time_s: 0.308251797
