mission: problem_1
approach: planner
seed: 111008
makespan_ticks: 452
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 109, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 446}
  task_1: {agent: agent_0, tick: 228}
  task_2: {agent: agent_9, tick: 258}
  task_3: {agent: agent_0, tick: 386}
  task_4: {agent: agent_5, tick: 40}
  task_5: {agent: agent_4, tick: 346}
  task_6: {agent: agent_2, tick: 449}
  task_7: {agent: agent_1, tick: 278}
  task_8: {agent: agent_3, tick: 328}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_3, tick: 69}
  task_11: {agent: agent_8, tick: 354}
  task_12: {agent: agent_3, tick: 271}
  task_13: {agent: agent_2, tick: 379}
  task_14: {agent: agent_6, tick: 439}
  task_15: {agent: agent_5, tick: 330}
  task_16: {agent: agent_6, tick: 250}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_8, tick: 295}
  task_19: {agent: agent_7, tick: 110}
  task_20: {agent: agent_0, tick: 294}
  task_21: {agent: agent_3, tick: 408}
  task_22: {agent: agent_6, tick: 410}
  task_23: {agent: agent_1, tick: 396}
  task_24: {agent: agent_7, tick: 266}
  task_25: {agent: agent_8, tick: 440}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_2, tick: 248}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_3, tick: 448}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_6, tick: 104}
  task_32: {agent: agent_0, tick: 451}
  task_33: {agent: agent_5, tick: 408}
  task_34: {agent: agent_2, tick: 88}
  task_35: {agent: agent_6, tick: 323}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_1, tick: 333}
  task_38: {agent: agent_4, tick: 402}
  task_39: {agent: agent_9, tick: 450}
  task_40: {agent: agent_2, tick: 401}
  task_41: {agent: agent_2, tick: 293}
  task_42: {agent: agent_9, tick: 381}
  task_43: {agent: agent_5, tick: 108}
  task_44: {agent: agent_5, tick: 259}
  task_45: {agent: agent_7, tick: 445}
  task_46: {agent: agent_5, tick: 443}
  task_47: {agent: agent_9, tick: 321}
  task_48: {agent: agent_4, tick: 307}
  task_49: {agent: agent_7, tick: 342}
wall_time_s: 0.178074167
