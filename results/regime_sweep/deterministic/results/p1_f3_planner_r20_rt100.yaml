mission: problem_1
approach: planner
seed: 113020
makespan_ticks: 757
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 76, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 241, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 507, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 460}
  task_1: {agent: agent_3, tick: 620}
  task_2: {agent: agent_0, tick: 234}
  task_3: {agent: agent_0, tick: 481}
  task_4: {agent: agent_1, tick: 465}
  task_5: {agent: agent_4, tick: 744}
  task_6: {agent: agent_5, tick: 629}
  task_7: {agent: agent_5, tick: 425}
  task_8: {agent: agent_3, tick: 672}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_5, tick: 233}
  task_11: {agent: agent_8, tick: 76}
  task_12: {agent: agent_5, tick: 66}
  task_13: {agent: agent_5, tick: 683}
  task_14: {agent: agent_6, tick: 675}
  task_15: {agent: agent_7, tick: 679}
  task_16: {agent: agent_7, tick: 402}
  task_17: {agent: agent_9, tick: 666}
  task_18: {agent: agent_3, tick: 459}
  task_19: {agent: agent_3, tick: 755}
  task_20: {agent: agent_0, tick: 685}
  task_21: {agent: agent_3, tick: 238}
  task_22: {agent: agent_2, tick: 225}
  task_23: {agent: agent_1, tick: 380}
  task_24: {agent: agent_5, tick: 492}
  task_25: {agent: agent_6, tick: 704}
  task_26: {agent: agent_0, tick: 756}
  task_27: {agent: agent_6, tick: 418}
  task_28: {agent: agent_1, tick: 442}
  task_29: {agent: agent_1, tick: 191}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_6, tick: 493}
  task_32: {agent: agent_0, tick: 405}
  task_33: {agent: agent_3, tick: 415}
  task_34: {agent: agent_6, tick: 362}
  task_35: {agent: agent_5, tick: 454}
  task_36: {agent: agent_0, tick: 73}
  task_37: {agent: agent_5, tick: 742}
  task_38: {agent: agent_4, tick: 416}
  task_39: {agent: agent_9, tick: 432}
  task_40: {agent: agent_0, tick: 181}
  task_41: {agent: agent_6, tick: 462}
  task_42: {agent: agent_9, tick: 66}
  task_43: {agent: agent_7, tick: 503}
  task_44: {agent: agent_7, tick: 712}
  task_45: {agent: agent_7, tick: 207}
  task_46: {agent: agent_3, tick: 367}
  task_47: {agent: agent_9, tick: 212}
  task_48: {agent: agent_4, tick: 705}
  task_49: {agent: agent_7, tick: 754}
wall_time_s: 0.333154664
