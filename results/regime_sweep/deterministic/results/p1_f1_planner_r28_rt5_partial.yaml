mission: problem_1
approach: planner
seed: 111028
makespan_ticks: 325
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 71, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 53}
  task_1: {agent: agent_0, tick: 199}
  task_2: {agent: agent_2, tick: 163}
  task_3: {agent: agent_4, tick: 157}
  task_4: {agent: agent_4, tick: 267}
  task_5: {agent: agent_0, tick: 115}
  task_6: {agent: agent_6, tick: 221}
  task_7: {agent: agent_1, tick: 319}
  task_8: {agent: agent_5, tick: 178}
  task_9: {agent: agent_7, tick: 177}
  task_10: {agent: agent_3, tick: 323}
  task_11: {agent: agent_7, tick: 217}
  task_12: {agent: agent_5, tick: 227}
  task_13: {agent: agent_1, tick: 246}
  task_14: {agent: agent_3, tick: 243}
  task_15: {agent: agent_7, tick: 135}
  task_16: {agent: agent_3, tick: 192}
  task_17: {agent: agent_2, tick: 305}
  task_18: {agent: agent_7, tick: 294}
  task_19: {agent: agent_8, tick: 203}
  task_20: {agent: agent_9, tick: 239}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_3, tick: 302}
  task_23: {agent: agent_4, tick: 323}
  task_24: {agent: agent_8, tick: 131}
  task_25: {agent: agent_6, tick: 320}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 115}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_1, tick: 131}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_3, tick: 149}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 323}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 250}
  task_36: {agent: agent_0, tick: 324}
  task_37: {agent: agent_0, tick: 284}
  task_38: {agent: agent_0, tick: 170}
  task_39: {agent: agent_9, tick: 158}
  task_40: {agent: agent_9, tick: 306}
  task_41: {agent: agent_2, tick: 254}
  task_42: {agent: agent_6, tick: 151}
  task_43: {agent: agent_8, tick: 293}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 119}
  task_46: {agent: agent_6, tick: 92}
  task_47: {agent: agent_2, tick: 113}
  task_48: {agent: agent_4, tick: 232}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.202704721
