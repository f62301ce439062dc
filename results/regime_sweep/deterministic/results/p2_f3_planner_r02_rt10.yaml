mission: problem_2
approach: planner
seed: 123002
makespan_ticks: 860
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 176, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 398, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 630, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_4, tick: 859}
  task_1: {agent: agent_1, tick: 222}
  task_2: {agent: agent_5, tick: 847}
  task_3: {agent: agent_5, tick: 321}
  task_4: {agent: agent_7, tick: 567}
  task_5: {agent: agent_2, tick: 702}
  task_6: {agent: agent_7, tick: 547}
  task_7: {agent: agent_0, tick: 815}
  task_8: {agent: agent_0, tick: 234}
  task_9: {agent: agent_7, tick: 322}
  task_10: {agent: agent_1, tick: 305}
  task_11: {agent: agent_3, tick: 744}
  task_12: {agent: agent_0, tick: 589}
  task_13: {agent: agent_4, tick: 302}
  task_14: {agent: agent_6, tick: 330}
  task_15: {agent: agent_4, tick: 119}
  task_16: {agent: agent_8, tick: 248}
  task_17: {agent: agent_1, tick: 166}
  task_18: {agent: agent_3, tick: 815}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_6, tick: 297}
  task_21: {agent: agent_5, tick: 804}
  task_22: {agent: agent_8, tick: 459}
  task_23: {agent: agent_8, tick: 522}
  task_24: {agent: agent_7, tick: 838}
  task_25: {agent: agent_6, tick: 95}
  task_26: {agent: agent_3, tick: 148}
  task_27: {agent: agent_4, tick: 139}
  task_28: {agent: agent_2, tick: 457}
  task_29: {agent: agent_0, tick: 732}
  task_30: {agent: agent_5, tick: 590}
  task_31: {agent: agent_1, tick: 392}
  task_32: {agent: agent_5, tick: 536}
  task_33: {agent: agent_6, tick: 594}
  task_34: {agent: agent_8, tick: 588}
  task_35: {agent: agent_4, tick: 459}
  task_36: {agent: agent_8, tick: 620}
  task_37: {agent: agent_3, tick: 108}
  task_38: {agent: agent_3, tick: 297}
  task_39: {agent: agent_2, tick: 341}
  task_40: {agent: agent_3, tick: 37}
  task_41: {agent: agent_7, tick: 611}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 716}
  task_44: {agent: agent_3, tick: 222}
  task_45: {agent: agent_9, tick: 148}
  task_46: {agent: agent_7, tick: 237}
  task_47: {agent: agent_9, tick: 69}
  task_48: {agent: agent_4, tick: 321}
  task_49: {agent: agent_4, tick: 723}
  task_50: {agent: agent_4, tick: 174}
  task_51: {agent: agent_8, tick: 284}
  task_52: {agent: agent_6, tick: 526}
  task_53: {agent: agent_8, tick: 543}
  task_54: {agent: agent_7, tick: 53}
  task_55: {agent: agent_5, tick: 265}
  task_56: {agent: agent_5, tick: 673}
  task_57: {agent: agent_3, tick: 75}
  task_58: {agent: agent_5, tick: 143}
  task_59: {agent: agent_5, tick: 92}
  task_60: {agent: agent_6, tick: 486}
  task_61: {agent: agent_0, tick: 126}
  task_62: {agent: agent_0, tick: 777}
  task_63: {agent: agent_0, tick: 300}
  task_64: {agent: agent_4, tick: 271}
  task_65: {agent: agent_5, tick: 433}
  task_66: {agent: agent_7, tick: 443}
  task_67: {agent: agent_0, tick: 382}
  task_68: {agent: agent_1, tick: 54}
  task_69: {agent: agent_5, tick: 351}
  task_70: {agent: agent_2, tick: 546}
  task_71: {agent: agent_0, tick: 484}
  task_72: {agent: agent_7, tick: 473}
  task_73: {agent: agent_6, tick: 740}
  task_74: {agent: agent_4, tick: 553}
  task_75: {agent: agent_4, tick: 497}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_2, tick: 515}
  task_78: {agent: agent_2, tick: 288}
  task_79: {agent: agent_5, tick: 20}
  task_80: {agent: agent_3, tick: 478}
  task_81: {agent: agent_3, tick: 498}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_3, tick: 556}
  task_84: {agent: agent_5, tick: 517}
  task_85: {agent: agent_6, tick: 856}
  task_86: {agent: agent_8, tick: 173}
  task_87: {agent: agent_1, tick: 121}
  task_88: {agent: agent_2, tick: 837}
  task_89: {agent: agent_3, tick: 354}
  task_90: {agent: agent_6, tick: 165}
  task_91: {agent: agent_4, tick: 394}
  task_92: {agent: agent_0, tick: 344}
  task_93: {agent: agent_4, tick: 605}
  task_94: {agent: agent_5, tick: 733}
  task_95: {agent: agent_3, tick: 395}
  task_96: {agent: agent_7, tick: 109}
  task_97: {agent: agent_8, tick: 347}
  task_98: {agent: agent_4, tick: 825}
  task_99: {agent: agent_8, tick: 140}
wall_time_s: 0.387535322
