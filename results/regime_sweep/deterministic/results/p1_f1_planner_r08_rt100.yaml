mission: problem_1
approach: planner
seed: 111008
makespan_ticks: 497
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 109, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 457}
  task_1: {agent: agent_0, tick: 406}
  task_2: {agent: agent_0, tick: 369}
  task_3: {agent: agent_0, tick: 287}
  task_4: {agent: agent_5, tick: 40}
  task_5: {agent: agent_0, tick: 495}
  task_6: {agent: agent_2, tick: 361}
  task_7: {agent: agent_3, tick: 487}
  task_8: {agent: agent_6, tick: 493}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_3, tick: 69}
  task_11: {agent: agent_8, tick: 407}
  task_12: {agent: agent_6, tick: 322}
  task_13: {agent: agent_1, tick: 494}
  task_14: {agent: agent_8, tick: 490}
  task_15: {agent: agent_7, tick: 419}
  task_16: {agent: agent_3, tick: 261}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_5, tick: 342}
  task_19: {agent: agent_7, tick: 110}
  task_20: {agent: agent_9, tick: 353}
  task_21: {agent: agent_2, tick: 466}
  task_22: {agent: agent_3, tick: 349}
  task_23: {agent: agent_5, tick: 408}
  task_24: {agent: agent_3, tick: 424}
  task_25: {agent: agent_7, tick: 288}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_2, tick: 248}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_0, tick: 324}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_6, tick: 104}
  task_32: {agent: agent_9, tick: 480}
  task_33: {agent: agent_5, tick: 298}
  task_34: {agent: agent_2, tick: 88}
  task_35: {agent: agent_6, tick: 356}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_2, tick: 321}
  task_38: {agent: agent_1, tick: 388}
  task_39: {agent: agent_6, tick: 422}
  task_40: {agent: agent_9, tick: 236}
  task_41: {agent: agent_5, tick: 463}
  task_42: {agent: agent_9, tick: 404}
  task_43: {agent: agent_5, tick: 108}
  task_44: {agent: agent_7, tick: 452}
  task_45: {agent: agent_8, tick: 240}
  task_46: {agent: agent_8, tick: 304}
  task_47: {agent: agent_2, tick: 496}
  task_48: {agent: agent_1, tick: 324}
  task_49: {agent: agent_8, tick: 384}
wall_time_s: 0.175035377
