mission: problem_1
approach: planner
seed: 111007
makespan_ticks: 346
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 81, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 133}
  task_1: {agent: agent_0, tick: 114}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_4, tick: 335}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_4, tick: 125}
  task_6: {agent: agent_3, tick: 163}
  task_7: {agent: agent_1, tick: 265}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 205}
  task_10: {agent: agent_5, tick: 340}
  task_11: {agent: agent_6, tick: 298}
  task_12: {agent: agent_3, tick: 225}
  task_13: {agent: agent_1, tick: 318}
  task_14: {agent: agent_8, tick: 345}
  task_15: {agent: agent_7, tick: 326}
  task_16: {agent: agent_7, tick: 214}
  task_17: {agent: agent_6, tick: 345}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_5, tick: 224}
  task_20: {agent: agent_9, tick: 247}
  task_21: {agent: agent_6, tick: 136}
  task_22: {agent: agent_5, tick: 319}
  task_23: {agent: agent_0, tick: 341}
  task_24: {agent: agent_8, tick: 127}
  task_25: {agent: agent_8, tick: 308}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_0, tick: 210}
  task_29: {agent: agent_4, tick: 253}
  task_30: {agent: agent_0, tick: 144}
  task_31: {agent: agent_6, tick: 279}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 183}
  task_34: {agent: agent_2, tick: 288}
  task_35: {agent: agent_2, tick: 162}
  task_36: {agent: agent_0, tick: 278}
  task_37: {agent: agent_2, tick: 228}
  task_38: {agent: agent_1, tick: 161}
  task_39: {agent: agent_9, tick: 165}
  task_40: {agent: agent_0, tick: 250}
  task_41: {agent: agent_2, tick: 344}
  task_42: {agent: agent_9, tick: 297}
  task_43: {agent: agent_7, tick: 156}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_3, tick: 272}
  task_46: {agent: agent_3, tick: 335}
  task_47: {agent: agent_9, tick: 345}
  task_48: {agent: agent_4, tick: 199}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.173509097
