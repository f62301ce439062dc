mission: problem_1
approach: planner
seed: 112003
makespan_ticks: 620
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 87, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_3, tick: 370, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 522}
  task_1: {agent: agent_5, tick: 24}
  task_2: {agent: agent_2, tick: 38}
  task_3: {agent: agent_4, tick: 615}
  task_4: {agent: agent_4, tick: 273}
  task_5: {agent: agent_3, tick: 528}
  task_6: {agent: agent_3, tick: 313}
  task_7: {agent: agent_0, tick: 285}
  task_8: {agent: agent_5, tick: 75}
  task_9: {agent: agent_8, tick: 246}
  task_10: {agent: agent_3, tick: 202}
  task_11: {agent: agent_8, tick: 286}
  task_12: {agent: agent_5, tick: 604}
  task_13: {agent: agent_3, tick: 70}
  task_14: {agent: agent_6, tick: 577}
  task_15: {agent: agent_8, tick: 529}
  task_16: {agent: agent_8, tick: 590}
  task_17: {agent: agent_9, tick: 568}
  task_18: {agent: agent_3, tick: 594}
  task_19: {agent: agent_7, tick: 520}
  task_20: {agent: agent_9, tick: 268}
  task_21: {agent: agent_5, tick: 274}
  task_22: {agent: agent_3, tick: 261}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 578}
  task_25: {agent: agent_6, tick: 540}
  task_26: {agent: agent_4, tick: 242}
  task_27: {agent: agent_2, tick: 349}
  task_28: {agent: agent_1, tick: 248}
  task_29: {agent: agent_4, tick: 326}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_6, tick: 209}
  task_32: {agent: agent_9, tick: 354}
  task_33: {agent: agent_2, tick: 619}
  task_34: {agent: agent_6, tick: 257}
  task_35: {agent: agent_5, tick: 351}
  task_36: {agent: agent_6, tick: 312}
  task_37: {agent: agent_0, tick: 339}
  task_38: {agent: agent_1, tick: 357}
  task_39: {agent: agent_0, tick: 529}
  task_40: {agent: agent_6, tick: 320}
  task_41: {agent: agent_2, tick: 505}
  task_42: {agent: agent_2, tick: 233}
  task_43: {agent: agent_7, tick: 287}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 553}
  task_46: {agent: agent_7, tick: 83}
  task_47: {agent: agent_0, tick: 614}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.264315435
