mission: problem_1
approach: glocal
seed: 113020
makespan_ticks: 368
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 76, repaired_by: agents, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_0, tick: 240, repaired_by: agents, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_2, tick: 277, repaired_by: agents, cause: injected, kind: partial, capability: lidar}
replans: {planner: 0, agents: 3}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_3, tick: 367}
  task_1: {agent: agent_0, tick: 153}
  task_2: {agent: agent_9, tick: 165}
  task_3: {agent: agent_4, tick: 270}
  task_4: {agent: agent_1, tick: 314}
  task_5: {agent: agent_4, tick: 314}
  task_6: {agent: agent_6, tick: 134}
  task_7: {agent: agent_4, tick: 93}
  task_8: {agent: agent_3, tick: 317}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_5, tick: 135}
  task_11: {agent: agent_8, tick: 76}
  task_12: {agent: agent_5, tick: 66}
  task_13: {agent: agent_2, tick: 141}
  task_14: {agent: agent_7, tick: 310}
  task_15: {agent: agent_7, tick: 188}
  task_16: {agent: agent_8, tick: 151}
  task_17: {agent: agent_9, tick: 309}
  task_18: {agent: agent_3, tick: 104}
  task_19: {agent: agent_8, tick: 316}
  task_20: {agent: agent_2, tick: 349}
  task_21: {agent: agent_3, tick: 236}
  task_22: {agent: agent_2, tick: 98}
  task_23: {agent: agent_1, tick: 154}
  task_24: {agent: agent_8, tick: 244}
  task_25: {agent: agent_7, tick: 274}
  task_26: {agent: agent_2, tick: 277}
  task_27: {agent: agent_6, tick: 314}
  task_28: {agent: agent_1, tick: 216}
  task_29: {agent: agent_1, tick: 88}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_8, tick: 108}
  task_32: {agent: agent_9, tick: 226}
  task_33: {agent: agent_3, tick: 151}
  task_34: {agent: agent_6, tick: 210}
  task_35: {agent: agent_2, tick: 191}
  task_36: {agent: agent_0, tick: 73}
  task_37: {agent: agent_1, tick: 283}
  task_38: {agent: agent_0, tick: 216}
  task_39: {agent: agent_0, tick: 295}
  task_40: {agent: agent_0, tick: 80}
  task_41: {agent: agent_6, tick: 266}
  task_42: {agent: agent_9, tick: 66}
  task_43: {agent: agent_6, tick: 94}
  task_44: {agent: agent_5, tick: 236}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_3, tick: 185}
  task_47: {agent: agent_9, tick: 114}
  task_48: {agent: agent_4, tick: 191}
  task_49: {agent: agent_5, tick: 278}
wall_time_s: 0.091950173
