mission: problem_1
approach: planner
seed: 112024
makespan_ticks: 583
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 83, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_5, tick: 308, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 240}
  task_1: {agent: agent_2, tick: 439}
  task_2: {agent: agent_0, tick: 220}
  task_3: {agent: agent_5, tick: 300}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_5, tick: 217}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_0, tick: 78}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 509}
  task_10: {agent: agent_3, tick: 78}
  task_11: {agent: agent_8, tick: 223}
  task_12: {agent: agent_2, tick: 306}
  task_13: {agent: agent_3, tick: 229}
  task_14: {agent: agent_6, tick: 276}
  task_15: {agent: agent_8, tick: 467}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_0, tick: 519}
  task_18: {agent: agent_8, tick: 556}
  task_19: {agent: agent_7, tick: 582}
  task_20: {agent: agent_9, tick: 464}
  task_21: {agent: agent_3, tick: 498}
  task_22: {agent: agent_6, tick: 246}
  task_23: {agent: agent_0, tick: 480}
  task_24: {agent: agent_7, tick: 236}
  task_25: {agent: agent_6, tick: 305}
  task_26: {agent: agent_1, tick: 556}
  task_27: {agent: agent_2, tick: 562}
  task_28: {agent: agent_0, tick: 580}
  task_29: {agent: agent_1, tick: 459}
  task_30: {agent: agent_2, tick: 469}
  task_31: {agent: agent_6, tick: 521}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_3, tick: 544}
  task_34: {agent: agent_6, tick: 473}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_2, tick: 218}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 297}
  task_39: {agent: agent_9, tick: 246}
  task_40: {agent: agent_2, tick: 75}
  task_41: {agent: agent_6, tick: 565}
  task_42: {agent: agent_9, tick: 515}
  task_43: {agent: agent_7, tick: 492}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 298}
  task_46: {agent: agent_3, tick: 579}
  task_47: {agent: agent_9, tick: 563}
  task_48: {agent: agent_0, tick: 297}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.264175168
