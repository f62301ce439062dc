mission: problem_1
approach: planner
seed: 113001
makespan_ticks: 653
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 137, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 255, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 375, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 589}
  task_1: {agent: agent_5, tick: 82}
  task_2: {agent: agent_9, tick: 32}
  task_3: {agent: agent_2, tick: 563}
  task_4: {agent: agent_6, tick: 35}
  task_5: {agent: agent_4, tick: 648}
  task_6: {agent: agent_3, tick: 547}
  task_7: {agent: agent_4, tick: 127}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 595}
  task_10: {agent: agent_2, tick: 120}
  task_11: {agent: agent_3, tick: 215}
  task_12: {agent: agent_2, tick: 349}
  task_13: {agent: agent_3, tick: 502}
  task_14: {agent: agent_8, tick: 455}
  task_15: {agent: agent_6, tick: 97}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_9, tick: 629}
  task_18: {agent: agent_8, tick: 642}
  task_19: {agent: agent_8, tick: 247}
  task_20: {agent: agent_0, tick: 543}
  task_21: {agent: agent_2, tick: 616}
  task_22: {agent: agent_2, tick: 98}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 579}
  task_25: {agent: agent_8, tick: 485}
  task_26: {agent: agent_4, tick: 490}
  task_27: {agent: agent_3, tick: 366}
  task_28: {agent: agent_0, tick: 73}
  task_29: {agent: agent_1, tick: 111}
  task_30: {agent: agent_0, tick: 350}
  task_31: {agent: agent_3, tick: 247}
  task_32: {agent: agent_9, tick: 93}
  task_33: {agent: agent_3, tick: 652}
  task_34: {agent: agent_3, tick: 58}
  task_35: {agent: agent_2, tick: 452}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_4, tick: 250}
  task_38: {agent: agent_4, tick: 618}
  task_39: {agent: agent_0, tick: 644}
  task_40: {agent: agent_9, tick: 546}
  task_41: {agent: agent_3, tick: 114}
  task_42: {agent: agent_9, tick: 231}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_7, tick: 359}
  task_45: {agent: agent_7, tick: 641}
  task_46: {agent: agent_7, tick: 479}
  task_47: {agent: agent_9, tick: 457}
  task_48: {agent: agent_4, tick: 554}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.32840796
