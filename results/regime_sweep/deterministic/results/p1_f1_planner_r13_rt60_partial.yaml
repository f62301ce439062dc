mission: problem_1
approach: planner
seed: 111013
makespan_ticks: 407
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 130, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 358}
  task_1: {agent: agent_4, tick: 307}
  task_2: {agent: agent_2, tick: 283}
  task_3: {agent: agent_4, tick: 269}
  task_4: {agent: agent_0, tick: 380}
  task_5: {agent: agent_4, tick: 396}
  task_6: {agent: agent_6, tick: 212}
  task_7: {agent: agent_0, tick: 240}
  task_8: {agent: agent_6, tick: 290}
  task_9: {agent: agent_8, tick: 291}
  task_10: {agent: agent_5, tick: 406}
  task_11: {agent: agent_8, tick: 65}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_4, tick: 71}
  task_14: {agent: agent_6, tick: 377}
  task_15: {agent: agent_8, tick: 249}
  task_16: {agent: agent_5, tick: 296}
  task_17: {agent: agent_9, tick: 305}
  task_18: {agent: agent_8, tick: 338}
  task_19: {agent: agent_7, tick: 261}
  task_20: {agent: agent_0, tick: 336}
  task_21: {agent: agent_2, tick: 360}
  task_22: {agent: agent_5, tick: 384}
  task_23: {agent: agent_1, tick: 401}
  task_24: {agent: agent_7, tick: 318}
  task_25: {agent: agent_6, tick: 406}
  task_26: {agent: agent_2, tick: 257}
  task_27: {agent: agent_3, tick: 81}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_2, tick: 399}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_8, tick: 47}
  task_32: {agent: agent_9, tick: 401}
  task_33: {agent: agent_5, tick: 65}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 113}
  task_36: {agent: agent_3, tick: 216}
  task_37: {agent: agent_3, tick: 404}
  task_38: {agent: agent_1, tick: 245}
  task_39: {agent: agent_2, tick: 101}
  task_40: {agent: agent_0, tick: 64}
  task_41: {agent: agent_5, tick: 255}
  task_42: {agent: agent_9, tick: 111}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_3, tick: 287}
  task_45: {agent: agent_6, tick: 63}
  task_46: {agent: agent_7, tick: 397}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_1, tick: 318}
  task_49: {agent: agent_3, tick: 329}
wall_time_s: 0.381516554
