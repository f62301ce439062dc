mission: problem_1
approach: adaptive
seed: 112028
makespan_ticks: 415
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 101, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_6, tick: 230, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 1, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 367}
  task_1: {agent: agent_0, tick: 201}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_1, tick: 218}
  task_4: {agent: agent_2, tick: 283}
  task_5: {agent: agent_4, tick: 100}
  task_6: {agent: agent_2, tick: 185}
  task_7: {agent: agent_1, tick: 104}
  task_8: {agent: agent_6, tick: 183}
  task_9: {agent: agent_7, tick: 59}
  task_10: {agent: agent_3, tick: 69}
  task_11: {agent: agent_5, tick: 133}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_1, tick: 391}
  task_14: {agent: agent_8, tick: 132}
  task_15: {agent: agent_3, tick: 409}
  task_16: {agent: agent_8, tick: 81}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_3, tick: 316}
  task_19: {agent: agent_6, tick: 354}
  task_20: {agent: agent_0, tick: 307}
  task_21: {agent: agent_2, tick: 367}
  task_22: {agent: agent_5, tick: 414}
  task_23: {agent: agent_3, tick: 197}
  task_24: {agent: agent_8, tick: 211}
  task_25: {agent: agent_3, tick: 102}
  task_26: {agent: agent_4, tick: 179}
  task_27: {agent: agent_5, tick: 274}
  task_28: {agent: agent_0, tick: 84}
  task_29: {agent: agent_1, tick: 276}
  task_30: {agent: agent_9, tick: 149}
  task_31: {agent: agent_7, tick: 220}
  task_32: {agent: agent_0, tick: 158}
  task_33: {agent: agent_2, tick: 413}
  task_34: {agent: agent_5, tick: 312}
  task_35: {agent: agent_2, tick: 214}
  task_36: {agent: agent_2, tick: 136}
  task_37: {agent: agent_4, tick: 272}
  task_38: {agent: agent_0, tick: 370}
  task_39: {agent: agent_9, tick: 226}
  task_40: {agent: agent_2, tick: 107}
  task_41: {agent: agent_5, tick: 186}
  task_42: {agent: agent_6, tick: 123}
  task_43: {agent: agent_7, tick: 149}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 295}
  task_46: {agent: agent_6, tick: 65}
  task_47: {agent: agent_6, tick: 45}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.169169401
