mission: problem_1
approach: planner
seed: 111001
makespan_ticks: 459
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 116, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 109}
  task_1: {agent: agent_4, tick: 77}
  task_2: {agent: agent_9, tick: 242}
  task_3: {agent: agent_1, tick: 351}
  task_4: {agent: agent_0, tick: 385}
  task_5: {agent: agent_1, tick: 456}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_6, tick: 266}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 333}
  task_10: {agent: agent_2, tick: 449}
  task_11: {agent: agent_8, tick: 373}
  task_12: {agent: agent_6, tick: 458}
  task_13: {agent: agent_6, tick: 319}
  task_14: {agent: agent_8, tick: 456}
  task_15: {agent: agent_7, tick: 97}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_8, tick: 293}
  task_19: {agent: agent_7, tick: 341}
  task_20: {agent: agent_0, tick: 74}
  task_21: {agent: agent_2, tick: 286}
  task_22: {agent: agent_2, tick: 427}
  task_23: {agent: agent_4, tick: 437}
  task_24: {agent: agent_6, tick: 407}
  task_25: {agent: agent_7, tick: 420}
  task_26: {agent: agent_4, tick: 295}
  task_27: {agent: agent_3, tick: 113}
  task_28: {agent: agent_0, tick: 303}
  task_29: {agent: agent_5, tick: 393}
  task_30: {agent: agent_9, tick: 258}
  task_31: {agent: agent_3, tick: 444}
  task_32: {agent: agent_0, tick: 449}
  task_33: {agent: agent_5, tick: 441}
  task_34: {agent: agent_3, tick: 58}
  task_35: {agent: agent_6, tick: 369}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 374}
  task_38: {agent: agent_1, tick: 426}
  task_39: {agent: agent_9, tick: 452}
  task_40: {agent: agent_0, tick: 343}
  task_41: {agent: agent_5, tick: 311}
  task_42: {agent: agent_9, tick: 384}
  task_43: {agent: agent_8, tick: 112}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_3, tick: 336}
  task_46: {agent: agent_5, tick: 39}
  task_47: {agent: agent_9, tick: 324}
  task_48: {agent: agent_1, tick: 272}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.177169458
