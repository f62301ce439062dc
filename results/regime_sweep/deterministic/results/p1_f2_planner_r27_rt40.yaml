mission: problem_1
approach: planner
seed: 112027
makespan_ticks: 464
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 96, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_7, tick: 339, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 291}
  task_1: {agent: agent_1, tick: 177}
  task_2: {agent: agent_0, tick: 172}
  task_3: {agent: agent_4, tick: 300}
  task_4: {agent: agent_0, tick: 187}
  task_5: {agent: agent_2, tick: 330}
  task_6: {agent: agent_5, tick: 166}
  task_7: {agent: agent_4, tick: 186}
  task_8: {agent: agent_6, tick: 64}
  task_9: {agent: agent_7, tick: 59}
  task_10: {agent: agent_5, tick: 290}
  task_11: {agent: agent_3, tick: 93}
  task_12: {agent: agent_2, tick: 231}
  task_13: {agent: agent_5, tick: 220}
  task_14: {agent: agent_6, tick: 251}
  task_15: {agent: agent_3, tick: 223}
  task_16: {agent: agent_6, tick: 290}
  task_17: {agent: agent_0, tick: 339}
  task_18: {agent: agent_3, tick: 283}
  task_19: {agent: agent_7, tick: 271}
  task_20: {agent: agent_9, tick: 319}
  task_21: {agent: agent_2, tick: 86}
  task_22: {agent: agent_6, tick: 222}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 329}
  task_25: {agent: agent_5, tick: 259}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_6, tick: 418}
  task_28: {agent: agent_1, tick: 261}
  task_29: {agent: agent_0, tick: 449}
  task_30: {agent: agent_0, tick: 209}
  task_31: {agent: agent_3, tick: 75}
  task_32: {agent: agent_9, tick: 183}
  task_33: {agent: agent_3, tick: 330}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 436}
  task_36: {agent: agent_4, tick: 432}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 426}
  task_39: {agent: agent_9, tick: 412}
  task_40: {agent: agent_0, tick: 256}
  task_41: {agent: agent_6, tick: 463}
  task_42: {agent: agent_9, tick: 247}
  task_43: {agent: agent_5, tick: 453}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 192}
  task_46: {agent: agent_8, tick: 73}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_3, tick: 442}
wall_time_s: 0.256716442
