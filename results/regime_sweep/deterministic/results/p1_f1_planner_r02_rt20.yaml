mission: problem_1
approach: planner
seed: 111002
makespan_ticks: 362
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 85, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 62}
  task_1: {agent: agent_5, tick: 137}
  task_2: {agent: agent_9, tick: 263}
  task_3: {agent: agent_1, tick: 356}
  task_4: {agent: agent_4, tick: 211}
  task_5: {agent: agent_6, tick: 277}
  task_6: {agent: agent_2, tick: 223}
  task_7: {agent: agent_1, tick: 170}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 62}
  task_10: {agent: agent_3, tick: 176}
  task_11: {agent: agent_8, tick: 271}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_1, tick: 223}
  task_14: {agent: agent_3, tick: 72}
  task_15: {agent: agent_7, tick: 330}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_9, tick: 349}
  task_18: {agent: agent_8, tick: 348}
  task_19: {agent: agent_7, tick: 176}
  task_20: {agent: agent_9, tick: 212}
  task_21: {agent: agent_6, tick: 212}
  task_22: {agent: agent_3, tick: 154}
  task_23: {agent: agent_3, tick: 346}
  task_24: {agent: agent_7, tick: 234}
  task_25: {agent: agent_8, tick: 190}
  task_26: {agent: agent_4, tick: 292}
  task_27: {agent: agent_2, tick: 361}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_6, tick: 145}
  task_30: {agent: agent_9, tick: 247}
  task_31: {agent: agent_3, tick: 318}
  task_32: {agent: agent_6, tick: 69}
  task_33: {agent: agent_5, tick: 332}
  task_34: {agent: agent_2, tick: 306}
  task_35: {agent: agent_2, tick: 188}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 180}
  task_38: {agent: agent_6, tick: 333}
  task_39: {agent: agent_2, tick: 134}
  task_40: {agent: agent_2, tick: 254}
  task_41: {agent: agent_3, tick: 287}
  task_42: {agent: agent_9, tick: 139}
  task_43: {agent: agent_5, tick: 216}
  task_44: {agent: agent_5, tick: 265}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_6, tick: 236}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 355}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.174722764
