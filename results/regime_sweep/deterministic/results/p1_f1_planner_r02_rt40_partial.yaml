mission: problem_1
approach: planner
seed: 111002
makespan_ticks: 357
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 85, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 62}
  task_1: {agent: agent_1, tick: 168}
  task_2: {agent: agent_9, tick: 350}
  task_3: {agent: agent_1, tick: 252}
  task_4: {agent: agent_1, tick: 289}
  task_5: {agent: agent_4, tick: 348}
  task_6: {agent: agent_6, tick: 264}
  task_7: {agent: agent_6, tick: 315}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 62}
  task_10: {agent: agent_3, tick: 251}
  task_11: {agent: agent_8, tick: 347}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_3, tick: 217}
  task_14: {agent: agent_3, tick: 72}
  task_15: {agent: agent_7, tick: 291}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_0, tick: 340}
  task_18: {agent: agent_5, tick: 269}
  task_19: {agent: agent_3, tick: 350}
  task_20: {agent: agent_9, tick: 232}
  task_21: {agent: agent_5, tick: 179}
  task_22: {agent: agent_3, tick: 174}
  task_23: {agent: agent_5, tick: 356}
  task_24: {agent: agent_6, tick: 229}
  task_25: {agent: agent_8, tick: 265}
  task_26: {agent: agent_4, tick: 191}
  task_27: {agent: agent_2, tick: 302}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_5, tick: 290}
  task_30: {agent: agent_0, tick: 250}
  task_31: {agent: agent_8, tick: 185}
  task_32: {agent: agent_6, tick: 69}
  task_33: {agent: agent_5, tick: 225}
  task_34: {agent: agent_2, tick: 247}
  task_35: {agent: agent_6, tick: 345}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_1, tick: 352}
  task_38: {agent: agent_4, tick: 319}
  task_39: {agent: agent_0, tick: 193}
  task_40: {agent: agent_9, tick: 298}
  task_41: {agent: agent_2, tick: 347}
  task_42: {agent: agent_9, tick: 159}
  task_43: {agent: agent_7, tick: 213}
  task_44: {agent: agent_6, tick: 146}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_7, tick: 355}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 254}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.177590751
