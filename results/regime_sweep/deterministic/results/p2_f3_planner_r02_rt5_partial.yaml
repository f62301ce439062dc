mission: problem_2
approach: planner
seed: 123002
makespan_ticks: 743
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 176, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_3, tick: 280, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_8, tick: 610, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 698}
  task_1: {agent: agent_1, tick: 438}
  task_2: {agent: agent_2, tick: 742}
  task_3: {agent: agent_6, tick: 326}
  task_4: {agent: agent_7, tick: 441}
  task_5: {agent: agent_2, tick: 534}
  task_6: {agent: agent_7, tick: 271}
  task_7: {agent: agent_1, tick: 516}
  task_8: {agent: agent_0, tick: 229}
  task_9: {agent: agent_9, tick: 488}
  task_10: {agent: agent_7, tick: 534}
  task_11: {agent: agent_4, tick: 343}
  task_12: {agent: agent_8, tick: 715}
  task_13: {agent: agent_4, tick: 263}
  task_14: {agent: agent_2, tick: 208}
  task_15: {agent: agent_4, tick: 119}
  task_16: {agent: agent_8, tick: 474}
  task_17: {agent: agent_1, tick: 166}
  task_18: {agent: agent_4, tick: 469}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_8, tick: 428}
  task_21: {agent: agent_3, tick: 365}
  task_22: {agent: agent_0, tick: 588}
  task_23: {agent: agent_1, tick: 377}
  task_24: {agent: agent_7, tick: 382}
  task_25: {agent: agent_6, tick: 95}
  task_26: {agent: agent_3, tick: 148}
  task_27: {agent: agent_4, tick: 139}
  task_28: {agent: agent_5, tick: 438}
  task_29: {agent: agent_8, tick: 359}
  task_30: {agent: agent_4, tick: 232}
  task_31: {agent: agent_1, tick: 270}
  task_32: {agent: agent_3, tick: 500}
  task_33: {agent: agent_6, tick: 737}
  task_34: {agent: agent_4, tick: 663}
  task_35: {agent: agent_5, tick: 596}
  task_36: {agent: agent_4, tick: 569}
  task_37: {agent: agent_3, tick: 108}
  task_38: {agent: agent_5, tick: 386}
  task_39: {agent: agent_2, tick: 349}
  task_40: {agent: agent_3, tick: 37}
  task_41: {agent: agent_9, tick: 606}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_9, tick: 244}
  task_44: {agent: agent_5, tick: 737}
  task_45: {agent: agent_9, tick: 148}
  task_46: {agent: agent_1, tick: 230}
  task_47: {agent: agent_9, tick: 69}
  task_48: {agent: agent_4, tick: 208}
  task_49: {agent: agent_3, tick: 463}
  task_50: {agent: agent_4, tick: 174}
  task_51: {agent: agent_8, tick: 547}
  task_52: {agent: agent_8, tick: 574}
  task_53: {agent: agent_4, tick: 592}
  task_54: {agent: agent_7, tick: 53}
  task_55: {agent: agent_5, tick: 565}
  task_56: {agent: agent_4, tick: 390}
  task_57: {agent: agent_3, tick: 75}
  task_58: {agent: agent_5, tick: 143}
  task_59: {agent: agent_5, tick: 92}
  task_60: {agent: agent_0, tick: 497}
  task_61: {agent: agent_0, tick: 126}
  task_62: {agent: agent_1, tick: 555}
  task_63: {agent: agent_9, tick: 425}
  task_64: {agent: agent_5, tick: 263}
  task_65: {agent: agent_6, tick: 468}
  task_66: {agent: agent_9, tick: 331}
  task_67: {agent: agent_9, tick: 566}
  task_68: {agent: agent_1, tick: 54}
  task_69: {agent: agent_8, tick: 507}
  task_70: {agent: agent_5, tick: 461}
  task_71: {agent: agent_0, tick: 422}
  task_72: {agent: agent_7, tick: 704}
  task_73: {agent: agent_8, tick: 665}
  task_74: {agent: agent_4, tick: 722}
  task_75: {agent: agent_5, tick: 656}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_2, tick: 273}
  task_78: {agent: agent_2, tick: 429}
  task_79: {agent: agent_5, tick: 20}
  task_80: {agent: agent_8, tick: 269}
  task_81: {agent: agent_6, tick: 430}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_6, tick: 567}
  task_84: {agent: agent_6, tick: 552}
  task_85: {agent: agent_4, tick: 532}
  task_86: {agent: agent_8, tick: 173}
  task_87: {agent: agent_1, tick: 121}
  task_88: {agent: agent_6, tick: 406}
  task_89: {agent: agent_6, tick: 273}
  task_90: {agent: agent_6, tick: 165}
  task_91: {agent: agent_0, tick: 363}
  task_92: {agent: agent_0, tick: 731}
  task_93: {agent: agent_2, tick: 680}
  task_94: {agent: agent_2, tick: 582}
  task_95: {agent: agent_3, tick: 572}
  task_96: {agent: agent_7, tick: 109}
  task_97: {agent: agent_1, tick: 313}
  task_98: {agent: agent_3, tick: 664}
  task_99: {agent: agent_8, tick: 140}
wall_time_s: 0.397035941
