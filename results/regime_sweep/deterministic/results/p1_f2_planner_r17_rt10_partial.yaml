mission: problem_1
approach: planner
seed: 112017
makespan_ticks: 399
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 81, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 143, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 142}
  task_1: {agent: agent_2, tick: 125}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_5, tick: 285}
  task_4: {agent: agent_5, tick: 194}
  task_5: {agent: agent_0, tick: 303}
  task_6: {agent: agent_6, tick: 207}
  task_7: {agent: agent_1, tick: 304}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 274}
  task_10: {agent: agent_3, tick: 345}
  task_11: {agent: agent_8, tick: 380}
  task_12: {agent: agent_5, tick: 138}
  task_13: {agent: agent_4, tick: 254}
  task_14: {agent: agent_3, tick: 265}
  task_15: {agent: agent_8, tick: 232}
  task_16: {agent: agent_6, tick: 124}
  task_17: {agent: agent_9, tick: 268}
  task_18: {agent: agent_8, tick: 321}
  task_19: {agent: agent_7, tick: 337}
  task_20: {agent: agent_2, tick: 375}
  task_21: {agent: agent_6, tick: 313}
  task_22: {agent: agent_3, tick: 323}
  task_23: {agent: agent_5, tick: 387}
  task_24: {agent: agent_7, tick: 266}
  task_25: {agent: agent_3, tick: 379}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 192}
  task_28: {agent: agent_4, tick: 338}
  task_29: {agent: agent_5, tick: 322}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_3, tick: 122}
  task_32: {agent: agent_9, tick: 364}
  task_33: {agent: agent_6, tick: 386}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_4, tick: 206}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 200}
  task_39: {agent: agent_2, tick: 293}
  task_40: {agent: agent_0, tick: 385}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_0, tick: 271}
  task_43: {agent: agent_8, tick: 142}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 398}
  task_46: {agent: agent_6, tick: 337}
  task_47: {agent: agent_0, tick: 210}
  task_48: {agent: agent_2, tick: 224}
  task_49: {agent: agent_7, tick: 173}
wall_time_s: 0.511619025
