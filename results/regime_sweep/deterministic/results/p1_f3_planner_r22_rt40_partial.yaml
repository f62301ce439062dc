mission: problem_1
approach: planner
seed: 113022
makespan_ticks: 558
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 134, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_0, tick: 313, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_2, tick: 391, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_3, tick: 390}
  task_1: {agent: agent_4, tick: 212}
  task_2: {agent: agent_0, tick: 308}
  task_3: {agent: agent_1, tick: 553}
  task_4: {agent: agent_1, tick: 375}
  task_5: {agent: agent_4, tick: 549}
  task_6: {agent: agent_3, tick: 196}
  task_7: {agent: agent_3, tick: 248}
  task_8: {agent: agent_6, tick: 64}
  task_9: {agent: agent_8, tick: 128}
  task_10: {agent: agent_2, tick: 386}
  task_11: {agent: agent_7, tick: 548}
  task_12: {agent: agent_6, tick: 113}
  task_13: {agent: agent_3, tick: 100}
  task_14: {agent: agent_5, tick: 555}
  task_15: {agent: agent_7, tick: 508}
  task_16: {agent: agent_7, tick: 239}
  task_17: {agent: agent_0, tick: 478}
  task_18: {agent: agent_8, tick: 88}
  task_19: {agent: agent_7, tick: 110}
  task_20: {agent: agent_0, tick: 268}
  task_21: {agent: agent_2, tick: 86}
  task_22: {agent: agent_3, tick: 557}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_5, tick: 229}
  task_25: {agent: agent_7, tick: 286}
  task_26: {agent: agent_1, tick: 126}
  task_27: {agent: agent_5, tick: 392}
  task_28: {agent: agent_4, tick: 466}
  task_29: {agent: agent_1, tick: 472}
  task_30: {agent: agent_9, tick: 85}
  task_31: {agent: agent_8, tick: 228}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_2, tick: 224}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_3, tick: 277}
  task_36: {agent: agent_1, tick: 262}
  task_37: {agent: agent_2, tick: 505}
  task_38: {agent: agent_4, tick: 275}
  task_39: {agent: agent_9, tick: 228}
  task_40: {agent: agent_6, tick: 281}
  task_41: {agent: agent_5, tick: 475}
  task_42: {agent: agent_0, tick: 112}
  task_43: {agent: agent_6, tick: 244}
  task_44: {agent: agent_8, tick: 549}
  task_45: {agent: agent_5, tick: 58}
  task_46: {agent: agent_8, tick: 487}
  task_47: {agent: agent_2, tick: 116}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.327366804
