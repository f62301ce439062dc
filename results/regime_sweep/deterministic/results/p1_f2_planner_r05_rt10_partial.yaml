mission: problem_1
approach: planner
seed: 112005
makespan_ticks: 380
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 68, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_5, tick: 191, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 317}
  task_1: {agent: agent_4, tick: 128}
  task_2: {agent: agent_9, tick: 187}
  task_3: {agent: agent_1, tick: 379}
  task_4: {agent: agent_0, tick: 210}
  task_5: {agent: agent_1, tick: 297}
  task_6: {agent: agent_3, tick: 154}
  task_7: {agent: agent_4, tick: 316}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_6, tick: 238}
  task_10: {agent: agent_3, tick: 371}
  task_11: {agent: agent_8, tick: 183}
  task_12: {agent: agent_2, tick: 257}
  task_13: {agent: agent_4, tick: 369}
  task_14: {agent: agent_3, tick: 291}
  task_15: {agent: agent_5, tick: 137}
  task_16: {agent: agent_5, tick: 241}
  task_17: {agent: agent_6, tick: 309}
  task_18: {agent: agent_7, tick: 344}
  task_19: {agent: agent_7, tick: 186}
  task_20: {agent: agent_2, tick: 146}
  task_21: {agent: agent_6, tick: 127}
  task_22: {agent: agent_3, tick: 350}
  task_23: {agent: agent_6, tick: 325}
  task_24: {agent: agent_8, tick: 375}
  task_25: {agent: agent_8, tick: 281}
  task_26: {agent: agent_1, tick: 140}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_4, tick: 189}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_5, tick: 326}
  task_32: {agent: agent_9, tick: 163}
  task_33: {agent: agent_6, tick: 174}
  task_34: {agent: agent_5, tick: 277}
  task_35: {agent: agent_2, tick: 374}
  task_36: {agent: agent_0, tick: 274}
  task_37: {agent: agent_0, tick: 325}
  task_38: {agent: agent_0, tick: 151}
  task_39: {agent: agent_9, tick: 348}
  task_40: {agent: agent_9, tick: 246}
  task_41: {agent: agent_5, tick: 370}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_8, tick: 129}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_7, tick: 257}
  task_46: {agent: agent_6, tick: 38}
  task_47: {agent: agent_6, tick: 64}
  task_48: {agent: agent_1, tick: 257}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.789437816
