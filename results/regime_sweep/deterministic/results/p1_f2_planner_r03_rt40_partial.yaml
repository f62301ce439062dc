mission: problem_1
approach: planner
seed: 112003
makespan_ticks: 500
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 87, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_3, tick: 310, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 402}
  task_1: {agent: agent_5, tick: 24}
  task_2: {agent: agent_2, tick: 38}
  task_3: {agent: agent_4, tick: 495}
  task_4: {agent: agent_4, tick: 213}
  task_5: {agent: agent_3, tick: 408}
  task_6: {agent: agent_3, tick: 253}
  task_7: {agent: agent_0, tick: 225}
  task_8: {agent: agent_5, tick: 75}
  task_9: {agent: agent_8, tick: 186}
  task_10: {agent: agent_3, tick: 142}
  task_11: {agent: agent_8, tick: 226}
  task_12: {agent: agent_5, tick: 484}
  task_13: {agent: agent_3, tick: 70}
  task_14: {agent: agent_6, tick: 457}
  task_15: {agent: agent_8, tick: 409}
  task_16: {agent: agent_8, tick: 470}
  task_17: {agent: agent_9, tick: 448}
  task_18: {agent: agent_3, tick: 474}
  task_19: {agent: agent_7, tick: 400}
  task_20: {agent: agent_9, tick: 208}
  task_21: {agent: agent_5, tick: 214}
  task_22: {agent: agent_3, tick: 201}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 458}
  task_25: {agent: agent_6, tick: 420}
  task_26: {agent: agent_4, tick: 182}
  task_27: {agent: agent_2, tick: 289}
  task_28: {agent: agent_1, tick: 188}
  task_29: {agent: agent_4, tick: 266}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_6, tick: 149}
  task_32: {agent: agent_9, tick: 294}
  task_33: {agent: agent_2, tick: 499}
  task_34: {agent: agent_6, tick: 197}
  task_35: {agent: agent_5, tick: 291}
  task_36: {agent: agent_6, tick: 252}
  task_37: {agent: agent_0, tick: 279}
  task_38: {agent: agent_1, tick: 297}
  task_39: {agent: agent_0, tick: 409}
  task_40: {agent: agent_6, tick: 260}
  task_41: {agent: agent_2, tick: 385}
  task_42: {agent: agent_2, tick: 173}
  task_43: {agent: agent_7, tick: 227}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 433}
  task_46: {agent: agent_7, tick: 83}
  task_47: {agent: agent_0, tick: 494}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.671778608
