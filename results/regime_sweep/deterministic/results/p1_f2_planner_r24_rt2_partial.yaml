mission: problem_1
approach: planner
seed: 112024
makespan_ticks: 363
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 83, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_3, tick: 188, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 275}
  task_1: {agent: agent_1, tick: 168}
  task_2: {agent: agent_0, tick: 276}
  task_3: {agent: agent_4, tick: 313}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_4, tick: 358}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_0, tick: 78}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_7, tick: 298}
  task_10: {agent: agent_3, tick: 78}
  task_11: {agent: agent_5, tick: 244}
  task_12: {agent: agent_2, tick: 362}
  task_13: {agent: agent_4, tick: 133}
  task_14: {agent: agent_3, tick: 331}
  task_15: {agent: agent_7, tick: 256}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_2, tick: 162}
  task_18: {agent: agent_8, tick: 339}
  task_19: {agent: agent_7, tick: 140}
  task_20: {agent: agent_0, tick: 174}
  task_21: {agent: agent_2, tick: 277}
  task_22: {agent: agent_3, tick: 138}
  task_23: {agent: agent_5, tick: 221}
  task_24: {agent: agent_3, tick: 268}
  task_25: {agent: agent_3, tick: 173}
  task_26: {agent: agent_1, tick: 353}
  task_27: {agent: agent_5, tick: 346}
  task_28: {agent: agent_0, tick: 338}
  task_29: {agent: agent_4, tick: 232}
  task_30: {agent: agent_9, tick: 224}
  task_31: {agent: agent_5, tick: 177}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 312}
  task_34: {agent: agent_6, tick: 185}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_6, tick: 135}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 231}
  task_39: {agent: agent_9, tick: 148}
  task_40: {agent: agent_2, tick: 75}
  task_41: {agent: agent_5, tick: 297}
  task_42: {agent: agent_0, tick: 240}
  task_43: {agent: agent_8, tick: 154}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 252}
  task_46: {agent: agent_7, tick: 358}
  task_47: {agent: agent_6, tick: 350}
  task_48: {agent: agent_1, tick: 148}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.377402117
