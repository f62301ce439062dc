mission: problem_1
approach: planner
seed: 113002
makespan_ticks: 653
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 93, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 360, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 507, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 205}
  task_1: {agent: agent_0, tick: 27}
  task_2: {agent: agent_6, tick: 232}
  task_3: {agent: agent_4, tick: 649}
  task_4: {agent: agent_4, tick: 38}
  task_5: {agent: agent_6, tick: 652}
  task_6: {agent: agent_5, tick: 93}
  task_7: {agent: agent_4, tick: 295}
  task_8: {agent: agent_6, tick: 196}
  task_9: {agent: agent_3, tick: 198}
  task_10: {agent: agent_3, tick: 490}
  task_11: {agent: agent_3, tick: 40}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_2, tick: 279}
  task_14: {agent: agent_7, tick: 587}
  task_15: {agent: agent_7, tick: 282}
  task_16: {agent: agent_3, tick: 352}
  task_17: {agent: agent_9, tick: 608}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_8, tick: 316}
  task_20: {agent: agent_9, tick: 326}
  task_21: {agent: agent_6, tick: 609}
  task_22: {agent: agent_2, tick: 236}
  task_23: {agent: agent_2, tick: 634}
  task_24: {agent: agent_8, tick: 245}
  task_25: {agent: agent_3, tick: 458}
  task_26: {agent: agent_4, tick: 208}
  task_27: {agent: agent_2, tick: 468}
  task_28: {agent: agent_0, tick: 359}
  task_29: {agent: agent_1, tick: 286}
  task_30: {agent: agent_0, tick: 462}
  task_31: {agent: agent_3, tick: 281}
  task_32: {agent: agent_6, tick: 294}
  task_33: {agent: agent_6, tick: 466}
  task_34: {agent: agent_3, tick: 328}
  task_35: {agent: agent_5, tick: 59}
  task_36: {agent: agent_4, tick: 348}
  task_37: {agent: agent_1, tick: 207}
  task_38: {agent: agent_0, tick: 261}
  task_39: {agent: agent_9, tick: 244}
  task_40: {agent: agent_9, tick: 466}
  task_41: {agent: agent_2, tick: 602}
  task_42: {agent: agent_6, tick: 42}
  task_43: {agent: agent_7, tick: 204}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 598}
  task_46: {agent: agent_7, tick: 347}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 90}
  task_49: {agent: agent_3, tick: 237}
wall_time_s: 0.320981398
