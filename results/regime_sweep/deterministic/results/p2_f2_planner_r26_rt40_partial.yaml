mission: problem_2
approach: planner
seed: 122026
makespan_ticks: 806
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 181, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_4, tick: 550, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 290}
  task_1: {agent: agent_9, tick: 325}
  task_2: {agent: agent_3, tick: 135}
  task_3: {agent: agent_5, tick: 547}
  task_4: {agent: agent_7, tick: 676}
  task_5: {agent: agent_2, tick: 546}
  task_6: {agent: agent_9, tick: 97}
  task_7: {agent: agent_7, tick: 300}
  task_8: {agent: agent_8, tick: 153}
  task_9: {agent: agent_1, tick: 361}
  task_10: {agent: agent_9, tick: 644}
  task_11: {agent: agent_3, tick: 484}
  task_12: {agent: agent_0, tick: 143}
  task_13: {agent: agent_3, tick: 515}
  task_14: {agent: agent_5, tick: 481}
  task_15: {agent: agent_3, tick: 736}
  task_16: {agent: agent_8, tick: 482}
  task_17: {agent: agent_9, tick: 454}
  task_18: {agent: agent_4, tick: 325}
  task_19: {agent: agent_5, tick: 783}
  task_20: {agent: agent_0, tick: 516}
  task_21: {agent: agent_3, tick: 634}
  task_22: {agent: agent_4, tick: 383}
  task_23: {agent: agent_1, tick: 72}
  task_24: {agent: agent_7, tick: 432}
  task_25: {agent: agent_2, tick: 788}
  task_26: {agent: agent_6, tick: 370}
  task_27: {agent: agent_8, tick: 299}
  task_28: {agent: agent_6, tick: 72}
  task_29: {agent: agent_0, tick: 64}
  task_30: {agent: agent_2, tick: 722}
  task_31: {agent: agent_1, tick: 432}
  task_32: {agent: agent_3, tick: 688}
  task_33: {agent: agent_2, tick: 326}
  task_34: {agent: agent_3, tick: 101}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_4, tick: 264}
  task_37: {agent: agent_0, tick: 249}
  task_38: {agent: agent_6, tick: 689}
  task_39: {agent: agent_6, tick: 250}
  task_40: {agent: agent_6, tick: 741}
  task_41: {agent: agent_1, tick: 255}
  task_42: {agent: agent_5, tick: 165}
  task_43: {agent: agent_0, tick: 633}
  task_44: {agent: agent_8, tick: 801}
  task_45: {agent: agent_0, tick: 803}
  task_46: {agent: agent_9, tick: 294}
  task_47: {agent: agent_6, tick: 139}
  task_48: {agent: agent_4, tick: 537}
  task_49: {agent: agent_8, tick: 267}
  task_50: {agent: agent_8, tick: 334}
  task_51: {agent: agent_0, tick: 304}
  task_52: {agent: agent_0, tick: 285}
  task_53: {agent: agent_3, tick: 376}
  task_54: {agent: agent_1, tick: 158}
  task_55: {agent: agent_3, tick: 310}
  task_56: {agent: agent_4, tick: 505}
  task_57: {agent: agent_2, tick: 454}
  task_58: {agent: agent_8, tick: 637}
  task_59: {agent: agent_6, tick: 805}
  task_60: {agent: agent_0, tick: 423}
  task_61: {agent: agent_4, tick: 803}
  task_62: {agent: agent_7, tick: 91}
  task_63: {agent: agent_7, tick: 633}
  task_64: {agent: agent_2, tick: 677}
  task_65: {agent: agent_6, tick: 513}
  task_66: {agent: agent_9, tick: 398}
  task_67: {agent: agent_7, tick: 54}
  task_68: {agent: agent_9, tick: 514}
  task_69: {agent: agent_5, tick: 624}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 163}
  task_72: {agent: agent_0, tick: 348}
  task_73: {agent: agent_6, tick: 330}
  task_74: {agent: agent_3, tick: 432}
  task_75: {agent: agent_3, tick: 360}
  task_76: {agent: agent_8, tick: 417}
  task_77: {agent: agent_6, tick: 443}
  task_78: {agent: agent_2, tick: 410}
  task_79: {agent: agent_5, tick: 509}
  task_80: {agent: agent_5, tick: 370}
  task_81: {agent: agent_6, tick: 539}
  task_82: {agent: agent_2, tick: 142}
  task_83: {agent: agent_4, tick: 723}
  task_84: {agent: agent_5, tick: 92}
  task_85: {agent: agent_4, tick: 445}
  task_86: {agent: agent_5, tick: 427}
  task_87: {agent: agent_0, tick: 712}
  task_88: {agent: agent_6, tick: 622}
  task_89: {agent: agent_4, tick: 683}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_4, tick: 108}
  task_92: {agent: agent_8, tick: 74}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_2, tick: 632}
  task_95: {agent: agent_8, tick: 713}
  task_96: {agent: agent_1, tick: 668}
  task_97: {agent: agent_1, tick: 766}
  task_98: {agent: agent_3, tick: 804}
  task_99: {agent: agent_5, tick: 708}
wall_time_s: 0.372887422
