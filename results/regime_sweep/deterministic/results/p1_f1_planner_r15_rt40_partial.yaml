mission: problem_1
approach: planner
seed: 111015
makespan_ticks: 347
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 85, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 346}
  task_1: {agent: agent_0, tick: 143}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_4, tick: 201}
  task_4: {agent: agent_1, tick: 260}
  task_5: {agent: agent_4, tick: 246}
  task_6: {agent: agent_2, tick: 157}
  task_7: {agent: agent_1, tick: 342}
  task_8: {agent: agent_5, tick: 333}
  task_9: {agent: agent_8, tick: 282}
  task_10: {agent: agent_2, tick: 259}
  task_11: {agent: agent_3, tick: 81}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_7, tick: 210}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_7, tick: 282}
  task_17: {agent: agent_0, tick: 340}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_5, tick: 208}
  task_20: {agent: agent_0, tick: 74}
  task_21: {agent: agent_6, tick: 183}
  task_22: {agent: agent_2, tick: 319}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_5, tick: 265}
  task_25: {agent: agent_7, tick: 240}
  task_26: {agent: agent_1, tick: 229}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_3, tick: 169}
  task_29: {agent: agent_6, tick: 343}
  task_30: {agent: agent_6, tick: 286}
  task_31: {agent: agent_7, tick: 339}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 229}
  task_34: {agent: agent_3, tick: 307}
  task_35: {agent: agent_2, tick: 84}
  task_36: {agent: agent_2, tick: 210}
  task_37: {agent: agent_0, tick: 257}
  task_38: {agent: agent_4, tick: 301}
  task_39: {agent: agent_9, tick: 316}
  task_40: {agent: agent_0, tick: 207}
  task_41: {agent: agent_3, tick: 265}
  task_42: {agent: agent_9, tick: 248}
  task_43: {agent: agent_8, tick: 200}
  task_44: {agent: agent_8, tick: 249}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_8, tick: 342}
  task_47: {agent: agent_9, tick: 187}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_3, tick: 199}
wall_time_s: 0.543323743
