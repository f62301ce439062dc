mission: problem_1
approach: planner
seed: 112005
makespan_ticks: 370
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 68, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_5, tick: 186, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 307}
  task_1: {agent: agent_4, tick: 123}
  task_2: {agent: agent_9, tick: 182}
  task_3: {agent: agent_1, tick: 369}
  task_4: {agent: agent_0, tick: 200}
  task_5: {agent: agent_1, tick: 287}
  task_6: {agent: agent_3, tick: 149}
  task_7: {agent: agent_4, tick: 306}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_6, tick: 228}
  task_10: {agent: agent_3, tick: 361}
  task_11: {agent: agent_8, tick: 178}
  task_12: {agent: agent_2, tick: 247}
  task_13: {agent: agent_4, tick: 359}
  task_14: {agent: agent_3, tick: 281}
  task_15: {agent: agent_5, tick: 132}
  task_16: {agent: agent_5, tick: 231}
  task_17: {agent: agent_6, tick: 299}
  task_18: {agent: agent_7, tick: 334}
  task_19: {agent: agent_7, tick: 181}
  task_20: {agent: agent_2, tick: 141}
  task_21: {agent: agent_6, tick: 122}
  task_22: {agent: agent_3, tick: 340}
  task_23: {agent: agent_6, tick: 315}
  task_24: {agent: agent_8, tick: 365}
  task_25: {agent: agent_8, tick: 271}
  task_26: {agent: agent_1, tick: 135}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_4, tick: 184}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_5, tick: 316}
  task_32: {agent: agent_9, tick: 158}
  task_33: {agent: agent_6, tick: 169}
  task_34: {agent: agent_5, tick: 267}
  task_35: {agent: agent_2, tick: 364}
  task_36: {agent: agent_0, tick: 264}
  task_37: {agent: agent_0, tick: 315}
  task_38: {agent: agent_0, tick: 146}
  task_39: {agent: agent_9, tick: 338}
  task_40: {agent: agent_9, tick: 236}
  task_41: {agent: agent_5, tick: 360}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_8, tick: 124}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_7, tick: 247}
  task_46: {agent: agent_6, tick: 38}
  task_47: {agent: agent_6, tick: 64}
  task_48: {agent: agent_1, tick: 247}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.459194883
