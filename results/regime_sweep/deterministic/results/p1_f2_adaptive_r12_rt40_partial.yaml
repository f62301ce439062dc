mission: problem_1
approach: adaptive
seed: 112012
makespan_ticks: 389
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 228, repaired_by: agents, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_6, tick: 283, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 372}
  task_1: {agent: agent_1, tick: 207}
  task_2: {agent: agent_9, tick: 209}
  task_3: {agent: agent_0, tick: 186}
  task_4: {agent: agent_0, tick: 96}
  task_5: {agent: agent_6, tick: 111}
  task_6: {agent: agent_3, tick: 117}
  task_7: {agent: agent_1, tick: 297}
  task_8: {agent: agent_6, tick: 64}
  task_9: {agent: agent_8, tick: 295}
  task_10: {agent: agent_5, tick: 307}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_3, tick: 179}
  task_13: {agent: agent_4, tick: 98}
  task_14: {agent: agent_3, tick: 62}
  task_15: {agent: agent_8, tick: 229}
  task_16: {agent: agent_8, tick: 74}
  task_17: {agent: agent_9, tick: 315}
  task_18: {agent: agent_7, tick: 49}
  task_19: {agent: agent_3, tick: 249}
  task_20: {agent: agent_9, tick: 100}
  task_21: {agent: agent_2, tick: 307}
  task_22: {agent: agent_5, tick: 285}
  task_23: {agent: agent_2, tick: 133}
  task_24: {agent: agent_7, tick: 207}
  task_25: {agent: agent_5, tick: 215}
  task_26: {agent: agent_4, tick: 254}
  task_27: {agent: agent_5, tick: 143}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_2, tick: 201}
  task_30: {agent: agent_9, tick: 225}
  task_31: {agent: agent_8, tick: 132}
  task_32: {agent: agent_9, tick: 186}
  task_33: {agent: agent_2, tick: 249}
  task_34: {agent: agent_5, tick: 388}
  task_35: {agent: agent_3, tick: 287}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_4, tick: 157}
  task_38: {agent: agent_1, tick: 178}
  task_39: {agent: agent_0, tick: 283}
  task_40: {agent: agent_6, tick: 261}
  task_41: {agent: agent_2, tick: 101}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_7, tick: 278}
  task_44: {agent: agent_8, tick: 262}
  task_45: {agent: agent_7, tick: 140}
  task_46: {agent: agent_6, tick: 146}
  task_47: {agent: agent_6, tick: 172}
  task_48: {agent: agent_4, tick: 318}
  task_49: {agent: agent_5, tick: 73}
wall_time_s: 0.094081869
