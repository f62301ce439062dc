mission: problem_1
approach: planner
seed: 111023
makespan_ticks: 442
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 150, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 396}
  task_1: {agent: agent_2, tick: 346}
  task_2: {agent: agent_0, tick: 102}
  task_3: {agent: agent_0, tick: 332}
  task_4: {agent: agent_0, tick: 413}
  task_5: {agent: agent_5, tick: 399}
  task_6: {agent: agent_6, tick: 277}
  task_7: {agent: agent_1, tick: 353}
  task_8: {agent: agent_2, tick: 102}
  task_9: {agent: agent_7, tick: 59}
  task_10: {agent: agent_3, tick: 294}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_6, tick: 128}
  task_13: {agent: agent_1, tick: 280}
  task_14: {agent: agent_3, tick: 331}
  task_15: {agent: agent_7, tick: 309}
  task_16: {agent: agent_7, tick: 413}
  task_17: {agent: agent_9, tick: 139}
  task_18: {agent: agent_5, tick: 125}
  task_19: {agent: agent_8, tick: 313}
  task_20: {agent: agent_6, tick: 78}
  task_21: {agent: agent_5, tick: 356}
  task_22: {agent: agent_3, tick: 99}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_8, tick: 371}
  task_25: {agent: agent_3, tick: 133}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_6, tick: 414}
  task_28: {agent: agent_1, tick: 430}
  task_29: {agent: agent_0, tick: 369}
  task_30: {agent: agent_0, tick: 86}
  task_31: {agent: agent_7, tick: 370}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 298}
  task_34: {agent: agent_6, tick: 359}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_1, tick: 119}
  task_37: {agent: agent_4, tick: 346}
  task_38: {agent: agent_4, tick: 125}
  task_39: {agent: agent_9, tick: 416}
  task_40: {agent: agent_6, tick: 307}
  task_41: {agent: agent_3, tick: 426}
  task_42: {agent: agent_9, tick: 348}
  task_43: {agent: agent_8, tick: 441}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 136}
  task_46: {agent: agent_5, tick: 434}
  task_47: {agent: agent_2, tick: 298}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_7, tick: 98}
wall_time_s: 0.3103463
