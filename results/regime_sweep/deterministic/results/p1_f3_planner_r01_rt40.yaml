mission: problem_1
approach: planner
seed: 113001
makespan_ticks: 593
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 137, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 235, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 335, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 529}
  task_1: {agent: agent_5, tick: 82}
  task_2: {agent: agent_9, tick: 32}
  task_3: {agent: agent_2, tick: 503}
  task_4: {agent: agent_6, tick: 35}
  task_5: {agent: agent_4, tick: 588}
  task_6: {agent: agent_3, tick: 487}
  task_7: {agent: agent_4, tick: 127}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 535}
  task_10: {agent: agent_2, tick: 120}
  task_11: {agent: agent_3, tick: 195}
  task_12: {agent: agent_2, tick: 309}
  task_13: {agent: agent_3, tick: 442}
  task_14: {agent: agent_8, tick: 395}
  task_15: {agent: agent_6, tick: 97}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_9, tick: 569}
  task_18: {agent: agent_8, tick: 582}
  task_19: {agent: agent_8, tick: 227}
  task_20: {agent: agent_0, tick: 483}
  task_21: {agent: agent_2, tick: 556}
  task_22: {agent: agent_2, tick: 98}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 519}
  task_25: {agent: agent_8, tick: 425}
  task_26: {agent: agent_4, tick: 430}
  task_27: {agent: agent_3, tick: 326}
  task_28: {agent: agent_0, tick: 73}
  task_29: {agent: agent_1, tick: 111}
  task_30: {agent: agent_0, tick: 310}
  task_31: {agent: agent_3, tick: 227}
  task_32: {agent: agent_9, tick: 93}
  task_33: {agent: agent_3, tick: 592}
  task_34: {agent: agent_3, tick: 58}
  task_35: {agent: agent_2, tick: 392}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_4, tick: 230}
  task_38: {agent: agent_4, tick: 558}
  task_39: {agent: agent_0, tick: 584}
  task_40: {agent: agent_9, tick: 486}
  task_41: {agent: agent_3, tick: 114}
  task_42: {agent: agent_9, tick: 211}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_7, tick: 319}
  task_45: {agent: agent_7, tick: 581}
  task_46: {agent: agent_7, tick: 419}
  task_47: {agent: agent_9, tick: 397}
  task_48: {agent: agent_4, tick: 494}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.335445627
