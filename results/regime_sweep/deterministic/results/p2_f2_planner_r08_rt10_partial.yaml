mission: problem_2
approach: planner
seed: 122008
makespan_ticks: 720
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 167, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_6, tick: 423, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 335}
  task_1: {agent: agent_7, tick: 669}
  task_2: {agent: agent_2, tick: 719}
  task_3: {agent: agent_4, tick: 487}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_2, tick: 683}
  task_6: {agent: agent_0, tick: 241}
  task_7: {agent: agent_7, tick: 374}
  task_8: {agent: agent_9, tick: 605}
  task_9: {agent: agent_1, tick: 331}
  task_10: {agent: agent_1, tick: 383}
  task_11: {agent: agent_3, tick: 231}
  task_12: {agent: agent_6, tick: 210}
  task_13: {agent: agent_9, tick: 227}
  task_14: {agent: agent_6, tick: 268}
  task_15: {agent: agent_8, tick: 399}
  task_16: {agent: agent_5, tick: 106}
  task_17: {agent: agent_7, tick: 485}
  task_18: {agent: agent_4, tick: 705}
  task_19: {agent: agent_5, tick: 717}
  task_20: {agent: agent_6, tick: 327}
  task_21: {agent: agent_3, tick: 333}
  task_22: {agent: agent_0, tick: 692}
  task_23: {agent: agent_0, tick: 417}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_2, tick: 30}
  task_26: {agent: agent_0, tick: 525}
  task_27: {agent: agent_4, tick: 74}
  task_28: {agent: agent_6, tick: 474}
  task_29: {agent: agent_0, tick: 127}
  task_30: {agent: agent_2, tick: 118}
  task_31: {agent: agent_0, tick: 340}
  task_32: {agent: agent_4, tick: 146}
  task_33: {agent: agent_6, tick: 155}
  task_34: {agent: agent_3, tick: 604}
  task_35: {agent: agent_3, tick: 381}
  task_36: {agent: agent_3, tick: 561}
  task_37: {agent: agent_0, tick: 553}
  task_38: {agent: agent_5, tick: 58}
  task_39: {agent: agent_3, tick: 712}
  task_40: {agent: agent_4, tick: 530}
  task_41: {agent: agent_7, tick: 526}
  task_42: {agent: agent_2, tick: 341}
  task_43: {agent: agent_7, tick: 337}
  task_44: {agent: agent_4, tick: 301}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 606}
  task_47: {agent: agent_6, tick: 78}
  task_48: {agent: agent_9, tick: 246}
  task_49: {agent: agent_5, tick: 325}
  task_50: {agent: agent_4, tick: 52}
  task_51: {agent: agent_9, tick: 370}
  task_52: {agent: agent_4, tick: 240}
  task_53: {agent: agent_4, tick: 632}
  task_54: {agent: agent_1, tick: 531}
  task_55: {agent: agent_4, tick: 598}
  task_56: {agent: agent_3, tick: 278}
  task_57: {agent: agent_5, tick: 539}
  task_58: {agent: agent_5, tick: 594}
  task_59: {agent: agent_2, tick: 545}
  task_60: {agent: agent_0, tick: 294}
  task_61: {agent: agent_9, tick: 656}
  task_62: {agent: agent_7, tick: 261}
  task_63: {agent: agent_1, tick: 267}
  task_64: {agent: agent_2, tick: 214}
  task_65: {agent: agent_5, tick: 202}
  task_66: {agent: agent_1, tick: 121}
  task_67: {agent: agent_1, tick: 192}
  task_68: {agent: agent_7, tick: 646}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_6, tick: 498}
  task_71: {agent: agent_9, tick: 315}
  task_72: {agent: agent_1, tick: 80}
  task_73: {agent: agent_3, tick: 74}
  task_74: {agent: agent_3, tick: 517}
  task_75: {agent: agent_3, tick: 144}
  task_76: {agent: agent_8, tick: 109}
  task_77: {agent: agent_6, tick: 392}
  task_78: {agent: agent_4, tick: 371}
  task_79: {agent: agent_5, tick: 621}
  task_80: {agent: agent_8, tick: 570}
  task_81: {agent: agent_8, tick: 507}
  task_82: {agent: agent_2, tick: 387}
  task_83: {agent: agent_8, tick: 144}
  task_84: {agent: agent_6, tick: 707}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_8, tick: 710}
  task_87: {agent: agent_1, tick: 606}
  task_88: {agent: agent_6, tick: 555}
  task_89: {agent: agent_6, tick: 632}
  task_90: {agent: agent_5, tick: 403}
  task_91: {agent: agent_9, tick: 513}
  task_92: {agent: agent_4, tick: 122}
  task_93: {agent: agent_2, tick: 89}
  task_94: {agent: agent_2, tick: 621}
  task_95: {agent: agent_8, tick: 215}
  task_96: {agent: agent_1, tick: 691}
  task_97: {agent: agent_0, tick: 636}
  task_98: {agent: agent_8, tick: 643}
  task_99: {agent: agent_8, tick: 278}
wall_time_s: 0.411906587
