mission: problem_1
approach: planner
seed: 112024
makespan_ticks: 403
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 83, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_5, tick: 218, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 150}
  task_1: {agent: agent_2, tick: 259}
  task_2: {agent: agent_0, tick: 130}
  task_3: {agent: agent_5, tick: 210}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_5, tick: 127}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_0, tick: 78}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 329}
  task_10: {agent: agent_3, tick: 78}
  task_11: {agent: agent_8, tick: 133}
  task_12: {agent: agent_2, tick: 216}
  task_13: {agent: agent_3, tick: 139}
  task_14: {agent: agent_6, tick: 186}
  task_15: {agent: agent_8, tick: 287}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_0, tick: 339}
  task_18: {agent: agent_8, tick: 376}
  task_19: {agent: agent_7, tick: 402}
  task_20: {agent: agent_9, tick: 284}
  task_21: {agent: agent_3, tick: 318}
  task_22: {agent: agent_6, tick: 156}
  task_23: {agent: agent_0, tick: 300}
  task_24: {agent: agent_7, tick: 146}
  task_25: {agent: agent_6, tick: 215}
  task_26: {agent: agent_1, tick: 376}
  task_27: {agent: agent_2, tick: 382}
  task_28: {agent: agent_0, tick: 400}
  task_29: {agent: agent_1, tick: 279}
  task_30: {agent: agent_2, tick: 289}
  task_31: {agent: agent_6, tick: 341}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_3, tick: 364}
  task_34: {agent: agent_6, tick: 293}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_2, tick: 128}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 207}
  task_39: {agent: agent_9, tick: 156}
  task_40: {agent: agent_2, tick: 75}
  task_41: {agent: agent_6, tick: 385}
  task_42: {agent: agent_9, tick: 335}
  task_43: {agent: agent_7, tick: 312}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 208}
  task_46: {agent: agent_3, tick: 399}
  task_47: {agent: agent_9, tick: 383}
  task_48: {agent: agent_0, tick: 207}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.424544918
