mission: problem_1
approach: planner
seed: 111013
makespan_ticks: 366
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 130, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 285}
  task_1: {agent: agent_3, tick: 365}
  task_2: {agent: agent_9, tick: 259}
  task_3: {agent: agent_1, tick: 364}
  task_4: {agent: agent_6, tick: 362}
  task_5: {agent: agent_5, tick: 356}
  task_6: {agent: agent_3, tick: 226}
  task_7: {agent: agent_0, tick: 200}
  task_8: {agent: agent_3, tick: 344}
  task_9: {agent: agent_8, tick: 215}
  task_10: {agent: agent_6, tick: 250}
  task_11: {agent: agent_8, tick: 65}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_4, tick: 71}
  task_14: {agent: agent_7, tick: 294}
  task_15: {agent: agent_8, tick: 355}
  task_16: {agent: agent_7, tick: 365}
  task_17: {agent: agent_2, tick: 314}
  task_18: {agent: agent_8, tick: 262}
  task_19: {agent: agent_7, tick: 221}
  task_20: {agent: agent_9, tick: 346}
  task_21: {agent: agent_5, tick: 290}
  task_22: {agent: agent_6, tick: 229}
  task_23: {agent: agent_2, tick: 331}
  task_24: {agent: agent_3, tick: 275}
  task_25: {agent: agent_7, tick: 323}
  task_26: {agent: agent_1, tick: 283}
  task_27: {agent: agent_3, tick: 81}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_5, tick: 224}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_8, tick: 47}
  task_32: {agent: agent_9, tick: 235}
  task_33: {agent: agent_5, tick: 65}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 113}
  task_36: {agent: agent_3, tick: 176}
  task_37: {agent: agent_6, tick: 330}
  task_38: {agent: agent_1, tick: 205}
  task_39: {agent: agent_2, tick: 101}
  task_40: {agent: agent_0, tick: 64}
  task_41: {agent: agent_2, tick: 264}
  task_42: {agent: agent_9, tick: 111}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_8, tick: 182}
  task_45: {agent: agent_6, tick: 63}
  task_46: {agent: agent_5, tick: 315}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 360}
  task_49: {agent: agent_5, tick: 170}
wall_time_s: 0.37242021
