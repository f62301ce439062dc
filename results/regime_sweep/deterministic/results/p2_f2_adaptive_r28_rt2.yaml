mission: problem_2
approach: adaptive
seed: 122028
makespan_ticks: 736
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 440, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 496, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 227}
  task_1: {agent: agent_1, tick: 348}
  task_2: {agent: agent_4, tick: 112}
  task_3: {agent: agent_5, tick: 362}
  task_4: {agent: agent_1, tick: 160}
  task_5: {agent: agent_5, tick: 559}
  task_6: {agent: agent_1, tick: 141}
  task_7: {agent: agent_0, tick: 320}
  task_8: {agent: agent_9, tick: 268}
  task_9: {agent: agent_1, tick: 245}
  task_10: {agent: agent_1, tick: 431}
  task_11: {agent: agent_4, tick: 204}
  task_12: {agent: agent_4, tick: 656}
  task_13: {agent: agent_9, tick: 548}
  task_14: {agent: agent_3, tick: 41}
  task_15: {agent: agent_3, tick: 682}
  task_16: {agent: agent_5, tick: 56}
  task_17: {agent: agent_1, tick: 77}
  task_18: {agent: agent_9, tick: 635}
  task_19: {agent: agent_8, tick: 153}
  task_20: {agent: agent_0, tick: 427}
  task_21: {agent: agent_4, tick: 267}
  task_22: {agent: agent_9, tick: 693}
  task_23: {agent: agent_1, tick: 705}
  task_24: {agent: agent_1, tick: 589}
  task_25: {agent: agent_2, tick: 572}
  task_26: {agent: agent_6, tick: 343}
  task_27: {agent: agent_5, tick: 644}
  task_28: {agent: agent_6, tick: 72}
  task_29: {agent: agent_0, tick: 286}
  task_30: {agent: agent_4, tick: 297}
  task_31: {agent: agent_9, tick: 472}
  task_32: {agent: agent_5, tick: 629}
  task_33: {agent: agent_6, tick: 193}
  task_34: {agent: agent_4, tick: 526}
  task_35: {agent: agent_5, tick: 467}
  task_36: {agent: agent_4, tick: 154}
  task_37: {agent: agent_8, tick: 673}
  task_38: {agent: agent_3, tick: 81}
  task_39: {agent: agent_5, tick: 158}
  task_40: {agent: agent_5, tick: 735}
  task_41: {agent: agent_7, tick: 531}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 305}
  task_44: {agent: agent_5, tick: 119}
  task_45: {agent: agent_3, tick: 499}
  task_46: {agent: agent_1, tick: 317}
  task_47: {agent: agent_4, tick: 721}
  task_48: {agent: agent_4, tick: 449}
  task_49: {agent: agent_4, tick: 407}
  task_50: {agent: agent_4, tick: 346}
  task_51: {agent: agent_9, tick: 44}
  task_52: {agent: agent_6, tick: 227}
  task_53: {agent: agent_8, tick: 468}
  task_54: {agent: agent_7, tick: 53}
  task_55: {agent: agent_5, tick: 436}
  task_56: {agent: agent_4, tick: 79}
  task_57: {agent: agent_6, tick: 380}
  task_58: {agent: agent_8, tick: 582}
  task_59: {agent: agent_6, tick: 295}
  task_60: {agent: agent_9, tick: 371}
  task_61: {agent: agent_9, tick: 213}
  task_62: {agent: agent_8, tick: 27}
  task_63: {agent: agent_9, tick: 150}
  task_64: {agent: agent_2, tick: 388}
  task_65: {agent: agent_2, tick: 178}
  task_66: {agent: agent_0, tick: 359}
  task_67: {agent: agent_7, tick: 574}
  task_68: {agent: agent_7, tick: 162}
  task_69: {agent: agent_5, tick: 290}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_0, tick: 100}
  task_72: {agent: agent_7, tick: 92}
  task_73: {agent: agent_8, tick: 644}
  task_74: {agent: agent_8, tick: 312}
  task_75: {agent: agent_4, tick: 568}
  task_76: {agent: agent_8, tick: 232}
  task_77: {agent: agent_6, tick: 129}
  task_78: {agent: agent_2, tick: 728}
  task_79: {agent: agent_5, tick: 323}
  task_80: {agent: agent_3, tick: 308}
  task_81: {agent: agent_3, tick: 328}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_0, tick: 214}
  task_84: {agent: agent_3, tick: 169}
  task_85: {agent: agent_8, tick: 394}
  task_86: {agent: agent_3, tick: 417}
  task_87: {agent: agent_7, tick: 229}
  task_88: {agent: agent_3, tick: 372}
  task_89: {agent: agent_2, tick: 247}
  task_90: {agent: agent_2, tick: 540}
  task_91: {agent: agent_0, tick: 175}
  task_92: {agent: agent_3, tick: 652}
  task_93: {agent: agent_2, tick: 436}
  task_94: {agent: agent_2, tick: 344}
  task_95: {agent: agent_5, tick: 240}
  task_96: {agent: agent_7, tick: 383}
  task_97: {agent: agent_1, tick: 641}
  task_98: {agent: agent_8, tick: 77}
  task_99: {agent: agent_3, tick: 561}
wall_time_s: 0.292823466
