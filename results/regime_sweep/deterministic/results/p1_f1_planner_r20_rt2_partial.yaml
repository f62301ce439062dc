mission: problem_1
approach: planner
seed: 111020
makespan_ticks: 343
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 110, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 334}
  task_1: {agent: agent_1, tick: 140}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_4, tick: 214}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_5, tick: 326}
  task_7: {agent: agent_2, tick: 185}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_3, tick: 310}
  task_11: {agent: agent_3, tick: 101}
  task_12: {agent: agent_2, tick: 107}
  task_13: {agent: agent_3, tick: 199}
  task_14: {agent: agent_3, tick: 230}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_6, tick: 330}
  task_17: {agent: agent_9, tick: 218}
  task_18: {agent: agent_8, tick: 82}
  task_19: {agent: agent_8, tick: 240}
  task_20: {agent: agent_0, tick: 100}
  task_21: {agent: agent_5, tick: 96}
  task_22: {agent: agent_3, tick: 289}
  task_23: {agent: agent_3, tick: 78}
  task_24: {agent: agent_5, tick: 272}
  task_25: {agent: agent_6, tick: 148}
  task_26: {agent: agent_1, tick: 265}
  task_27: {agent: agent_6, tick: 245}
  task_28: {agent: agent_1, tick: 342}
  task_29: {agent: agent_2, tick: 268}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_7, tick: 329}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_2, tick: 316}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 291}
  task_36: {agent: agent_6, tick: 90}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_4, tick: 290}
  task_39: {agent: agent_0, tick: 224}
  task_40: {agent: agent_6, tick: 97}
  task_41: {agent: agent_6, tick: 289}
  task_42: {agent: agent_0, tick: 155}
  task_43: {agent: agent_7, tick: 259}
  task_44: {agent: agent_8, tick: 126}
  task_45: {agent: agent_5, tick: 204}
  task_46: {agent: agent_8, tick: 329}
  task_47: {agent: agent_0, tick: 308}
  task_48: {agent: agent_1, tick: 203}
  task_49: {agent: agent_7, tick: 170}
wall_time_s: 0.171034893
