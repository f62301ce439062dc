mission: problem_1
approach: planner
seed: 111020
makespan_ticks: 351
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 110, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 342}
  task_1: {agent: agent_1, tick: 148}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_4, tick: 222}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_5, tick: 334}
  task_7: {agent: agent_2, tick: 193}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_3, tick: 318}
  task_11: {agent: agent_3, tick: 101}
  task_12: {agent: agent_2, tick: 107}
  task_13: {agent: agent_3, tick: 207}
  task_14: {agent: agent_3, tick: 238}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_6, tick: 338}
  task_17: {agent: agent_9, tick: 226}
  task_18: {agent: agent_8, tick: 82}
  task_19: {agent: agent_8, tick: 256}
  task_20: {agent: agent_0, tick: 100}
  task_21: {agent: agent_5, tick: 96}
  task_22: {agent: agent_3, tick: 297}
  task_23: {agent: agent_3, tick: 78}
  task_24: {agent: agent_5, tick: 280}
  task_25: {agent: agent_6, tick: 156}
  task_26: {agent: agent_1, tick: 273}
  task_27: {agent: agent_6, tick: 253}
  task_28: {agent: agent_1, tick: 350}
  task_29: {agent: agent_2, tick: 276}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_7, tick: 337}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_2, tick: 324}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 299}
  task_36: {agent: agent_6, tick: 90}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_4, tick: 298}
  task_39: {agent: agent_0, tick: 232}
  task_40: {agent: agent_6, tick: 97}
  task_41: {agent: agent_6, tick: 297}
  task_42: {agent: agent_0, tick: 163}
  task_43: {agent: agent_7, tick: 267}
  task_44: {agent: agent_8, tick: 141}
  task_45: {agent: agent_5, tick: 212}
  task_46: {agent: agent_8, tick: 344}
  task_47: {agent: agent_0, tick: 316}
  task_48: {agent: agent_1, tick: 211}
  task_49: {agent: agent_7, tick: 178}
wall_time_s: 0.169740777
