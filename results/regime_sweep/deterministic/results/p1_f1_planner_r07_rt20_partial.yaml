mission: problem_1
approach: planner
seed: 111007
makespan_ticks: 361
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 81, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 148}
  task_1: {agent: agent_0, tick: 129}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_4, tick: 350}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_4, tick: 140}
  task_6: {agent: agent_3, tick: 178}
  task_7: {agent: agent_1, tick: 280}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 220}
  task_10: {agent: agent_5, tick: 355}
  task_11: {agent: agent_6, tick: 313}
  task_12: {agent: agent_3, tick: 240}
  task_13: {agent: agent_1, tick: 333}
  task_14: {agent: agent_8, tick: 360}
  task_15: {agent: agent_7, tick: 341}
  task_16: {agent: agent_7, tick: 229}
  task_17: {agent: agent_6, tick: 360}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_5, tick: 239}
  task_20: {agent: agent_9, tick: 262}
  task_21: {agent: agent_6, tick: 151}
  task_22: {agent: agent_5, tick: 334}
  task_23: {agent: agent_0, tick: 356}
  task_24: {agent: agent_8, tick: 142}
  task_25: {agent: agent_8, tick: 323}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_0, tick: 225}
  task_29: {agent: agent_4, tick: 268}
  task_30: {agent: agent_0, tick: 159}
  task_31: {agent: agent_6, tick: 294}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 198}
  task_34: {agent: agent_2, tick: 303}
  task_35: {agent: agent_2, tick: 177}
  task_36: {agent: agent_0, tick: 293}
  task_37: {agent: agent_2, tick: 243}
  task_38: {agent: agent_1, tick: 176}
  task_39: {agent: agent_9, tick: 180}
  task_40: {agent: agent_0, tick: 265}
  task_41: {agent: agent_2, tick: 359}
  task_42: {agent: agent_9, tick: 312}
  task_43: {agent: agent_7, tick: 171}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_3, tick: 287}
  task_46: {agent: agent_3, tick: 350}
  task_47: {agent: agent_9, tick: 360}
  task_48: {agent: agent_4, tick: 214}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.192125965
