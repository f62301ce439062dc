mission: problem_1
approach: adaptive
seed: 113013
makespan_ticks: 398
tick_s: 1.0
failures:
  - {agent: agent_7, tick: 126, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_5, tick: 240, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_3, tick: 325, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 3}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 281}
  task_1: {agent: agent_6, tick: 27}
  task_2: {agent: agent_9, tick: 294}
  task_3: {agent: agent_0, tick: 197}
  task_4: {agent: agent_6, tick: 64}
  task_5: {agent: agent_4, tick: 294}
  task_6: {agent: agent_2, tick: 136}
  task_7: {agent: agent_2, tick: 188}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_2, tick: 237}
  task_11: {agent: agent_6, tick: 106}
  task_12: {agent: agent_5, tick: 125}
  task_13: {agent: agent_4, tick: 193}
  task_14: {agent: agent_8, tick: 366}
  task_15: {agent: agent_8, tick: 116}
  task_16: {agent: agent_6, tick: 270}
  task_17: {agent: agent_6, tick: 152}
  task_18: {agent: agent_3, tick: 292}
  task_19: {agent: agent_7, tick: 110}
  task_20: {agent: agent_9, tick: 254}
  task_21: {agent: agent_3, tick: 175}
  task_22: {agent: agent_2, tick: 297}
  task_23: {agent: agent_4, tick: 95}
  task_24: {agent: agent_8, tick: 303}
  task_25: {agent: agent_8, tick: 395}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_3, tick: 313}
  task_30: {agent: agent_9, tick: 172}
  task_31: {agent: agent_6, tick: 355}
  task_32: {agent: agent_9, tick: 143}
  task_33: {agent: agent_3, tick: 248}
  task_34: {agent: agent_6, tick: 246}
  task_35: {agent: agent_2, tick: 102}
  task_36: {agent: agent_1, tick: 114}
  task_37: {agent: agent_1, tick: 75}
  task_38: {agent: agent_1, tick: 237}
  task_39: {agent: agent_0, tick: 283}
  task_40: {agent: agent_6, tick: 295}
  task_41: {agent: agent_6, tick: 204}
  task_42: {agent: agent_9, tick: 66}
  task_43: {agent: agent_8, tick: 248}
  task_44: {agent: agent_8, tick: 168}
  task_45: {agent: agent_5, tick: 176}
  task_46: {agent: agent_3, tick: 200}
  task_47: {agent: agent_0, tick: 120}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_6, tick: 397}
wall_time_s: 0.092162536
