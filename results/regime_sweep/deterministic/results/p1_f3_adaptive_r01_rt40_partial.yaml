mission: problem_1
approach: adaptive
seed: 113001
makespan_ticks: 386
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 137, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_3, tick: 255, repaired_by: agents, cause: injected, kind: partial, capability: camera}
  - {agent: agent_2, tick: 295, repaired_by: agents, cause: injected, kind: partial, capability: gripper}
replans: {planner: 0, agents: 3}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 287}
  task_1: {agent: agent_5, tick: 82}
  task_2: {agent: agent_9, tick: 32}
  task_3: {agent: agent_1, tick: 192}
  task_4: {agent: agent_6, tick: 35}
  task_5: {agent: agent_1, tick: 236}
  task_6: {agent: agent_2, tick: 225}
  task_7: {agent: agent_4, tick: 127}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_3, tick: 206}
  task_10: {agent: agent_2, tick: 120}
  task_11: {agent: agent_7, tick: 260}
  task_12: {agent: agent_3, tick: 346}
  task_13: {agent: agent_4, tick: 180}
  task_14: {agent: agent_7, tick: 188}
  task_15: {agent: agent_6, tick: 97}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_0, tick: 385}
  task_18: {agent: agent_6, tick: 328}
  task_19: {agent: agent_8, tick: 150}
  task_20: {agent: agent_9, tick: 229}
  task_21: {agent: agent_6, tick: 237}
  task_22: {agent: agent_2, tick: 98}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_8, tick: 207}
  task_25: {agent: agent_7, tick: 152}
  task_26: {agent: agent_0, tick: 236}
  task_27: {agent: agent_2, tick: 327}
  task_28: {agent: agent_0, tick: 73}
  task_29: {agent: agent_1, tick: 111}
  task_30: {agent: agent_0, tick: 259}
  task_31: {agent: agent_3, tick: 146}
  task_32: {agent: agent_9, tick: 93}
  task_33: {agent: agent_6, tick: 284}
  task_34: {agent: agent_3, tick: 58}
  task_35: {agent: agent_2, tick: 191}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_0, tick: 139}
  task_38: {agent: agent_1, tick: 292}
  task_39: {agent: agent_9, tick: 283}
  task_40: {agent: agent_2, tick: 256}
  task_41: {agent: agent_3, tick: 114}
  task_42: {agent: agent_9, tick: 157}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_3, tick: 240}
  task_45: {agent: agent_8, tick: 270}
  task_46: {agent: agent_6, tick: 162}
  task_47: {agent: agent_6, tick: 188}
  task_48: {agent: agent_5, tick: 145}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.095312661
