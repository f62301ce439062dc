mission: problem_1
approach: planner
seed: 113012
makespan_ticks: 488
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 131, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 268, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_7, tick: 344, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 122}
  task_1: {agent: agent_0, tick: 344}
  task_2: {agent: agent_2, tick: 228}
  task_3: {agent: agent_1, tick: 248}
  task_4: {agent: agent_1, tick: 158}
  task_5: {agent: agent_0, tick: 191}
  task_6: {agent: agent_3, tick: 232}
  task_7: {agent: agent_5, tick: 192}
  task_8: {agent: agent_2, tick: 192}
  task_9: {agent: agent_7, tick: 231}
  task_10: {agent: agent_5, tick: 96}
  task_11: {agent: agent_7, tick: 180}
  task_12: {agent: agent_3, tick: 312}
  task_13: {agent: agent_4, tick: 71}
  task_14: {agent: agent_3, tick: 92}
  task_15: {agent: agent_7, tick: 97}
  task_16: {agent: agent_5, tick: 245}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_7, tick: 305}
  task_19: {agent: agent_8, tick: 191}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_3, tick: 414}
  task_22: {agent: agent_6, tick: 327}
  task_23: {agent: agent_6, tick: 80}
  task_24: {agent: agent_3, tick: 179}
  task_25: {agent: agent_5, tick: 469}
  task_26: {agent: agent_0, tick: 416}
  task_27: {agent: agent_5, tick: 318}
  task_28: {agent: agent_1, tick: 127}
  task_29: {agent: agent_1, tick: 294}
  task_30: {agent: agent_9, tick: 217}
  task_31: {agent: agent_8, tick: 376}
  task_32: {agent: agent_9, tick: 188}
  task_33: {agent: agent_3, tick: 487}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_3, tick: 198}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_6, tick: 221}
  task_38: {agent: agent_0, tick: 247}
  task_39: {agent: agent_9, tick: 383}
  task_40: {agent: agent_6, tick: 238}
  task_41: {agent: agent_5, tick: 389}
  task_42: {agent: agent_0, tick: 321}
  task_43: {agent: agent_8, tick: 476}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_6, tick: 435}
  task_46: {agent: agent_3, tick: 439}
  task_47: {agent: agent_0, tick: 122}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.320058752
