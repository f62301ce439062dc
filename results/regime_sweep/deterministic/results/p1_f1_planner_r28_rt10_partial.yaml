mission: problem_1
approach: planner
seed: 111028
makespan_ticks: 330
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 71, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 53}
  task_1: {agent: agent_0, tick: 204}
  task_2: {agent: agent_2, tick: 168}
  task_3: {agent: agent_4, tick: 162}
  task_4: {agent: agent_4, tick: 272}
  task_5: {agent: agent_0, tick: 120}
  task_6: {agent: agent_6, tick: 226}
  task_7: {agent: agent_1, tick: 324}
  task_8: {agent: agent_5, tick: 183}
  task_9: {agent: agent_7, tick: 182}
  task_10: {agent: agent_3, tick: 328}
  task_11: {agent: agent_7, tick: 222}
  task_12: {agent: agent_5, tick: 232}
  task_13: {agent: agent_1, tick: 251}
  task_14: {agent: agent_3, tick: 248}
  task_15: {agent: agent_7, tick: 140}
  task_16: {agent: agent_3, tick: 197}
  task_17: {agent: agent_2, tick: 310}
  task_18: {agent: agent_7, tick: 299}
  task_19: {agent: agent_8, tick: 208}
  task_20: {agent: agent_9, tick: 244}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_3, tick: 307}
  task_23: {agent: agent_4, tick: 328}
  task_24: {agent: agent_8, tick: 136}
  task_25: {agent: agent_6, tick: 325}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 120}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_1, tick: 136}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_3, tick: 154}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 328}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 255}
  task_36: {agent: agent_0, tick: 329}
  task_37: {agent: agent_0, tick: 289}
  task_38: {agent: agent_0, tick: 175}
  task_39: {agent: agent_9, tick: 163}
  task_40: {agent: agent_9, tick: 311}
  task_41: {agent: agent_2, tick: 259}
  task_42: {agent: agent_6, tick: 156}
  task_43: {agent: agent_8, tick: 298}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 124}
  task_46: {agent: agent_6, tick: 97}
  task_47: {agent: agent_2, tick: 118}
  task_48: {agent: agent_4, tick: 237}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.338253274
