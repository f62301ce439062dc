mission: problem_1
approach: planner
seed: 112017
makespan_ticks: 646
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 81, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_7, tick: 269, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 589}
  task_1: {agent: agent_4, tick: 494}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_4, tick: 456}
  task_4: {agent: agent_6, tick: 451}
  task_5: {agent: agent_5, tick: 248}
  task_6: {agent: agent_5, tick: 555}
  task_7: {agent: agent_1, tick: 539}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_3, tick: 501}
  task_10: {agent: agent_6, tick: 609}
  task_11: {agent: agent_3, tick: 449}
  task_12: {agent: agent_5, tick: 505}
  task_13: {agent: agent_4, tick: 585}
  task_14: {agent: agent_6, tick: 581}
  task_15: {agent: agent_6, tick: 443}
  task_16: {agent: agent_3, tick: 399}
  task_17: {agent: agent_9, tick: 604}
  task_18: {agent: agent_3, tick: 547}
  task_19: {agent: agent_8, tick: 585}
  task_20: {agent: agent_0, tick: 543}
  task_21: {agent: agent_5, tick: 419}
  task_22: {agent: agent_5, tick: 634}
  task_23: {agent: agent_1, tick: 617}
  task_24: {agent: agent_8, tick: 514}
  task_25: {agent: agent_6, tick: 642}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 229}
  task_28: {agent: agent_4, tick: 251}
  task_29: {agent: agent_1, tick: 421}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_8, tick: 251}
  task_32: {agent: agent_0, tick: 448}
  task_33: {agent: agent_3, tick: 594}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_4, tick: 629}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 245}
  task_39: {agent: agent_0, tick: 643}
  task_40: {agent: agent_9, tick: 520}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_9, tick: 231}
  task_43: {agent: agent_8, tick: 458}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 645}
  task_46: {agent: agent_3, tick: 629}
  task_47: {agent: agent_9, tick: 432}
  task_48: {agent: agent_0, tick: 244}
  task_49: {agent: agent_6, tick: 495}
wall_time_s: 1.817579136
