mission: problem_1
approach: planner
seed: 112022
makespan_ticks: 365
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 116, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_2, tick: 218, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 258}
  task_1: {agent: agent_0, tick: 258}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_0, tick: 205}
  task_4: {agent: agent_2, tick: 363}
  task_5: {agent: agent_1, tick: 319}
  task_6: {agent: agent_2, tick: 43}
  task_7: {agent: agent_4, tick: 299}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 200}
  task_10: {agent: agent_2, tick: 92}
  task_11: {agent: agent_8, tick: 243}
  task_12: {agent: agent_2, tick: 317}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_7, tick: 187}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_3, tick: 254}
  task_17: {agent: agent_6, tick: 364}
  task_18: {agent: agent_6, tick: 166}
  task_19: {agent: agent_7, tick: 293}
  task_20: {agent: agent_0, tick: 100}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_3, tick: 204}
  task_23: {agent: agent_5, tick: 240}
  task_24: {agent: agent_7, tick: 350}
  task_25: {agent: agent_8, tick: 329}
  task_26: {agent: agent_1, tick: 212}
  task_27: {agent: agent_3, tick: 346}
  task_28: {agent: agent_5, tick: 197}
  task_29: {agent: agent_4, tick: 178}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_3, tick: 86}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 340}
  task_34: {agent: agent_3, tick: 291}
  task_35: {agent: agent_2, tick: 175}
  task_36: {agent: agent_4, tick: 352}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_0, tick: 361}
  task_39: {agent: agent_9, tick: 165}
  task_40: {agent: agent_9, tick: 359}
  task_41: {agent: agent_3, tick: 55}
  task_42: {agent: agent_0, tick: 302}
  task_43: {agent: agent_6, tick: 274}
  task_44: {agent: agent_8, tick: 113}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_6, tick: 84}
  task_47: {agent: agent_9, tick: 271}
  task_48: {agent: agent_1, tick: 279}
  task_49: {agent: agent_8, tick: 161}
wall_time_s: 0.260454198
