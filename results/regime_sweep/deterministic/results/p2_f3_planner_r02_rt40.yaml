mission: problem_2
approach: planner
seed: 123002
makespan_ticks: 950
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 176, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 428, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 690, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_4, tick: 949}
  task_1: {agent: agent_1, tick: 252}
  task_2: {agent: agent_5, tick: 937}
  task_3: {agent: agent_5, tick: 351}
  task_4: {agent: agent_7, tick: 627}
  task_5: {agent: agent_2, tick: 792}
  task_6: {agent: agent_7, tick: 607}
  task_7: {agent: agent_0, tick: 905}
  task_8: {agent: agent_0, tick: 264}
  task_9: {agent: agent_7, tick: 352}
  task_10: {agent: agent_1, tick: 335}
  task_11: {agent: agent_3, tick: 834}
  task_12: {agent: agent_0, tick: 649}
  task_13: {agent: agent_4, tick: 332}
  task_14: {agent: agent_6, tick: 360}
  task_15: {agent: agent_4, tick: 119}
  task_16: {agent: agent_8, tick: 278}
  task_17: {agent: agent_1, tick: 166}
  task_18: {agent: agent_3, tick: 905}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_6, tick: 327}
  task_21: {agent: agent_5, tick: 894}
  task_22: {agent: agent_8, tick: 519}
  task_23: {agent: agent_8, tick: 582}
  task_24: {agent: agent_7, tick: 928}
  task_25: {agent: agent_6, tick: 95}
  task_26: {agent: agent_3, tick: 148}
  task_27: {agent: agent_4, tick: 139}
  task_28: {agent: agent_2, tick: 517}
  task_29: {agent: agent_0, tick: 822}
  task_30: {agent: agent_5, tick: 650}
  task_31: {agent: agent_1, tick: 422}
  task_32: {agent: agent_5, tick: 596}
  task_33: {agent: agent_6, tick: 654}
  task_34: {agent: agent_8, tick: 648}
  task_35: {agent: agent_4, tick: 519}
  task_36: {agent: agent_8, tick: 680}
  task_37: {agent: agent_3, tick: 108}
  task_38: {agent: agent_3, tick: 327}
  task_39: {agent: agent_2, tick: 371}
  task_40: {agent: agent_3, tick: 37}
  task_41: {agent: agent_7, tick: 671}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 806}
  task_44: {agent: agent_3, tick: 252}
  task_45: {agent: agent_9, tick: 148}
  task_46: {agent: agent_7, tick: 267}
  task_47: {agent: agent_9, tick: 69}
  task_48: {agent: agent_4, tick: 351}
  task_49: {agent: agent_4, tick: 813}
  task_50: {agent: agent_4, tick: 174}
  task_51: {agent: agent_8, tick: 314}
  task_52: {agent: agent_6, tick: 586}
  task_53: {agent: agent_8, tick: 603}
  task_54: {agent: agent_7, tick: 53}
  task_55: {agent: agent_5, tick: 295}
  task_56: {agent: agent_5, tick: 763}
  task_57: {agent: agent_3, tick: 75}
  task_58: {agent: agent_5, tick: 143}
  task_59: {agent: agent_5, tick: 92}
  task_60: {agent: agent_6, tick: 546}
  task_61: {agent: agent_0, tick: 126}
  task_62: {agent: agent_0, tick: 867}
  task_63: {agent: agent_0, tick: 330}
  task_64: {agent: agent_4, tick: 301}
  task_65: {agent: agent_5, tick: 493}
  task_66: {agent: agent_7, tick: 503}
  task_67: {agent: agent_0, tick: 412}
  task_68: {agent: agent_1, tick: 54}
  task_69: {agent: agent_5, tick: 381}
  task_70: {agent: agent_2, tick: 606}
  task_71: {agent: agent_0, tick: 544}
  task_72: {agent: agent_7, tick: 533}
  task_73: {agent: agent_6, tick: 830}
  task_74: {agent: agent_4, tick: 613}
  task_75: {agent: agent_4, tick: 557}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_2, tick: 575}
  task_78: {agent: agent_2, tick: 318}
  task_79: {agent: agent_5, tick: 20}
  task_80: {agent: agent_3, tick: 538}
  task_81: {agent: agent_3, tick: 558}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_3, tick: 616}
  task_84: {agent: agent_5, tick: 577}
  task_85: {agent: agent_6, tick: 946}
  task_86: {agent: agent_8, tick: 173}
  task_87: {agent: agent_1, tick: 121}
  task_88: {agent: agent_2, tick: 927}
  task_89: {agent: agent_3, tick: 384}
  task_90: {agent: agent_6, tick: 165}
  task_91: {agent: agent_4, tick: 424}
  task_92: {agent: agent_0, tick: 374}
  task_93: {agent: agent_4, tick: 665}
  task_94: {agent: agent_5, tick: 823}
  task_95: {agent: agent_3, tick: 425}
  task_96: {agent: agent_7, tick: 109}
  task_97: {agent: agent_8, tick: 377}
  task_98: {agent: agent_4, tick: 915}
  task_99: {agent: agent_8, tick: 140}
wall_time_s: 0.388082524
