mission: problem_1
approach: adaptive
seed: 111028
makespan_ticks: 315
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 71, repaired_by: agents, cause: injected, kind: partial, capability: gripper}
replans: {planner: 0, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 53}
  task_1: {agent: agent_1, tick: 275}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_4, tick: 158}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_4, tick: 263}
  task_6: {agent: agent_5, tick: 199}
  task_7: {agent: agent_1, tick: 223}
  task_8: {agent: agent_6, tick: 228}
  task_9: {agent: agent_7, tick: 227}
  task_10: {agent: agent_3, tick: 194}
  task_11: {agent: agent_7, tick: 176}
  task_12: {agent: agent_5, tick: 112}
  task_13: {agent: agent_0, tick: 262}
  task_14: {agent: agent_8, tick: 275}
  task_15: {agent: agent_7, tick: 97}
  task_16: {agent: agent_3, tick: 115}
  task_17: {agent: agent_2, tick: 221}
  task_18: {agent: agent_7, tick: 274}
  task_19: {agent: agent_8, tick: 202}
  task_20: {agent: agent_6, tick: 179}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_3, tick: 254}
  task_23: {agent: agent_2, tick: 183}
  task_24: {agent: agent_5, tick: 164}
  task_25: {agent: agent_3, tick: 162}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 81}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_4, tick: 76}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_7, tick: 157}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_2, tick: 101}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 272}
  task_36: {agent: agent_0, tick: 213}
  task_37: {agent: agent_1, tick: 155}
  task_38: {agent: agent_4, tick: 233}
  task_39: {agent: agent_9, tick: 271}
  task_40: {agent: agent_6, tick: 314}
  task_41: {agent: agent_2, tick: 272}
  task_42: {agent: agent_9, tick: 203}
  task_43: {agent: agent_8, tick: 112}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 274}
  task_46: {agent: agent_6, tick: 84}
  task_47: {agent: agent_9, tick: 143}
  task_48: {agent: agent_0, tick: 126}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.335577933
