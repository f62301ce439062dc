mission: problem_1
approach: adaptive
seed: 113022
makespan_ticks: 482
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 134, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_3, tick: 313, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_2, tick: 346, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 3}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 184}
  task_1: {agent: agent_6, tick: 193}
  task_2: {agent: agent_0, tick: 280}
  task_3: {agent: agent_4, tick: 162}
  task_4: {agent: agent_0, tick: 295}
  task_5: {agent: agent_1, tick: 270}
  task_6: {agent: agent_3, tick: 145}
  task_7: {agent: agent_3, tick: 197}
  task_8: {agent: agent_6, tick: 64}
  task_9: {agent: agent_8, tick: 128}
  task_10: {agent: agent_5, tick: 370}
  task_11: {agent: agent_3, tick: 259}
  task_12: {agent: agent_6, tick: 113}
  task_13: {agent: agent_3, tick: 100}
  task_14: {agent: agent_5, tick: 290}
  task_15: {agent: agent_7, tick: 264}
  task_16: {agent: agent_5, tick: 207}
  task_17: {agent: agent_2, tick: 298}
  task_18: {agent: agent_8, tick: 88}
  task_19: {agent: agent_7, tick: 110}
  task_20: {agent: agent_9, tick: 168}
  task_21: {agent: agent_2, tick: 86}
  task_22: {agent: agent_5, tick: 349}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_7, tick: 168}
  task_25: {agent: agent_5, tick: 254}
  task_26: {agent: agent_1, tick: 126}
  task_27: {agent: agent_2, tick: 242}
  task_28: {agent: agent_0, tick: 244}
  task_29: {agent: agent_0, tick: 167}
  task_30: {agent: agent_9, tick: 85}
  task_31: {agent: agent_3, tick: 291}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 291}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 147}
  task_36: {agent: agent_4, tick: 294}
  task_37: {agent: agent_4, tick: 255}
  task_38: {agent: agent_1, tick: 240}
  task_39: {agent: agent_9, tick: 222}
  task_40: {agent: agent_9, tick: 300}
  task_41: {agent: agent_5, tick: 481}
  task_42: {agent: agent_0, tick: 112}
  task_43: {agent: agent_5, tick: 148}
  task_44: {agent: agent_7, tick: 297}
  task_45: {agent: agent_5, tick: 58}
  task_46: {agent: agent_6, tick: 242}
  task_47: {agent: agent_2, tick: 116}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.092604792
