mission: problem_1
approach: planner
seed: 112003
makespan_ticks: 454
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 87, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 188, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 149}
  task_1: {agent: agent_5, tick: 24}
  task_2: {agent: agent_2, tick: 38}
  task_3: {agent: agent_1, tick: 358}
  task_4: {agent: agent_0, tick: 350}
  task_5: {agent: agent_1, tick: 402}
  task_6: {agent: agent_2, tick: 232}
  task_7: {agent: agent_1, tick: 167}
  task_8: {agent: agent_5, tick: 75}
  task_9: {agent: agent_8, tick: 299}
  task_10: {agent: agent_3, tick: 381}
  task_11: {agent: agent_7, tick: 177}
  task_12: {agent: agent_2, tick: 313}
  task_13: {agent: agent_3, tick: 70}
  task_14: {agent: agent_8, tick: 424}
  task_15: {agent: agent_8, tick: 257}
  task_16: {agent: agent_8, tick: 373}
  task_17: {agent: agent_6, tick: 143}
  task_18: {agent: agent_5, tick: 377}
  task_19: {agent: agent_7, tick: 392}
  task_20: {agent: agent_9, tick: 178}
  task_21: {agent: agent_5, tick: 329}
  task_22: {agent: agent_3, tick: 441}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 321}
  task_25: {agent: agent_3, tick: 130}
  task_26: {agent: agent_5, tick: 177}
  task_27: {agent: agent_3, tick: 275}
  task_28: {agent: agent_1, tick: 255}
  task_29: {agent: agent_5, tick: 398}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_7, tick: 220}
  task_32: {agent: agent_0, tick: 327}
  task_33: {agent: agent_5, tick: 271}
  task_34: {agent: agent_3, tick: 219}
  task_35: {agent: agent_2, tick: 262}
  task_36: {agent: agent_3, tick: 332}
  task_37: {agent: agent_0, tick: 413}
  task_38: {agent: agent_0, tick: 155}
  task_39: {agent: agent_9, tick: 362}
  task_40: {agent: agent_0, tick: 431}
  task_41: {agent: agent_2, tick: 429}
  task_42: {agent: agent_0, tick: 251}
  task_43: {agent: agent_8, tick: 148}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 453}
  task_46: {agent: agent_7, tick: 83}
  task_47: {agent: agent_9, tick: 270}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.278144184
