mission: problem_1
approach: planner
seed: 112027
makespan_ticks: 374
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 96, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_5, tick: 274, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 317}
  task_1: {agent: agent_4, tick: 263}
  task_2: {agent: agent_9, tick: 172}
  task_3: {agent: agent_1, tick: 216}
  task_4: {agent: agent_1, tick: 252}
  task_5: {agent: agent_4, tick: 231}
  task_6: {agent: agent_5, tick: 131}
  task_7: {agent: agent_4, tick: 151}
  task_8: {agent: agent_6, tick: 64}
  task_9: {agent: agent_7, tick: 59}
  task_10: {agent: agent_6, tick: 156}
  task_11: {agent: agent_3, tick: 93}
  task_12: {agent: agent_5, tick: 267}
  task_13: {agent: agent_3, tick: 215}
  task_14: {agent: agent_8, tick: 246}
  task_15: {agent: agent_7, tick: 253}
  task_16: {agent: agent_8, tick: 335}
  task_17: {agent: agent_2, tick: 241}
  task_18: {agent: agent_6, tick: 373}
  task_19: {agent: agent_5, tick: 213}
  task_20: {agent: agent_0, tick: 335}
  task_21: {agent: agent_2, tick: 86}
  task_22: {agent: agent_6, tick: 215}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 369}
  task_25: {agent: agent_8, tick: 292}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_2, tick: 363}
  task_28: {agent: agent_1, tick: 314}
  task_29: {agent: agent_1, tick: 134}
  task_30: {agent: agent_0, tick: 371}
  task_31: {agent: agent_3, tick: 75}
  task_32: {agent: agent_9, tick: 148}
  task_33: {agent: agent_2, tick: 136}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 321}
  task_36: {agent: agent_3, tick: 167}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_0, tick: 159}
  task_39: {agent: agent_9, tick: 325}
  task_40: {agent: agent_9, tick: 220}
  task_41: {agent: agent_2, tick: 314}
  task_42: {agent: agent_0, tick: 205}
  task_43: {agent: agent_7, tick: 175}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_3, tick: 341}
  task_46: {agent: agent_8, tick: 73}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_8, tick: 160}
wall_time_s: 0.250374501
