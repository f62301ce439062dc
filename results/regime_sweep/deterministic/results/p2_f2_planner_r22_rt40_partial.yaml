mission: problem_2
approach: planner
seed: 122022
makespan_ticks: 856
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 186, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 530, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 411}
  task_1: {agent: agent_0, tick: 168}
  task_2: {agent: agent_6, tick: 449}
  task_3: {agent: agent_5, tick: 44}
  task_4: {agent: agent_7, tick: 163}
  task_5: {agent: agent_4, tick: 855}
  task_6: {agent: agent_7, tick: 497}
  task_7: {agent: agent_1, tick: 142}
  task_8: {agent: agent_0, tick: 392}
  task_9: {agent: agent_7, tick: 104}
  task_10: {agent: agent_1, tick: 499}
  task_11: {agent: agent_3, tick: 152}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_8, tick: 270}
  task_14: {agent: agent_2, tick: 447}
  task_15: {agent: agent_8, tick: 771}
  task_16: {agent: agent_4, tick: 178}
  task_17: {agent: agent_0, tick: 645}
  task_18: {agent: agent_6, tick: 422}
  task_19: {agent: agent_3, tick: 677}
  task_20: {agent: agent_6, tick: 124}
  task_21: {agent: agent_4, tick: 673}
  task_22: {agent: agent_4, tick: 797}
  task_23: {agent: agent_9, tick: 278}
  task_24: {agent: agent_1, tick: 690}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_4, tick: 383}
  task_27: {agent: agent_3, tick: 340}
  task_28: {agent: agent_2, tick: 656}
  task_29: {agent: agent_3, tick: 433}
  task_30: {agent: agent_4, tick: 615}
  task_31: {agent: agent_1, tick: 744}
  task_32: {agent: agent_3, tick: 354}
  task_33: {agent: agent_2, tick: 296}
  task_34: {agent: agent_8, tick: 128}
  task_35: {agent: agent_4, tick: 47}
  task_36: {agent: agent_5, tick: 849}
  task_37: {agent: agent_6, tick: 264}
  task_38: {agent: agent_6, tick: 66}
  task_39: {agent: agent_2, tick: 721}
  task_40: {agent: agent_2, tick: 399}
  task_41: {agent: agent_0, tick: 66}
  task_42: {agent: agent_3, tick: 809}
  task_43: {agent: agent_1, tick: 106}
  task_44: {agent: agent_4, tick: 335}
  task_45: {agent: agent_6, tick: 834}
  task_46: {agent: agent_1, tick: 399}
  task_47: {agent: agent_6, tick: 756}
  task_48: {agent: agent_0, tick: 138}
  task_49: {agent: agent_8, tick: 851}
  task_50: {agent: agent_5, tick: 614}
  task_51: {agent: agent_9, tick: 135}
  task_52: {agent: agent_9, tick: 116}
  task_53: {agent: agent_6, tick: 350}
  task_54: {agent: agent_9, tick: 71}
  task_55: {agent: agent_4, tick: 109}
  task_56: {agent: agent_4, tick: 717}
  task_57: {agent: agent_6, tick: 301}
  task_58: {agent: agent_8, tick: 661}
  task_59: {agent: agent_2, tick: 366}
  task_60: {agent: agent_4, tick: 470}
  task_61: {agent: agent_0, tick: 444}
  task_62: {agent: agent_7, tick: 261}
  task_63: {agent: agent_7, tick: 349}
  task_64: {agent: agent_5, tick: 724}
  task_65: {agent: agent_5, tick: 415}
  task_66: {agent: agent_9, tick: 672}
  task_67: {agent: agent_7, tick: 396}
  task_68: {agent: agent_7, tick: 705}
  task_69: {agent: agent_5, tick: 142}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_3, tick: 323}
  task_72: {agent: agent_8, tick: 342}
  task_73: {agent: agent_6, tick: 675}
  task_74: {agent: agent_3, tick: 100}
  task_75: {agent: agent_5, tick: 806}
  task_76: {agent: agent_5, tick: 109}
  task_77: {agent: agent_4, tick: 282}
  task_78: {agent: agent_2, tick: 800}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_5, tick: 370}
  task_81: {agent: agent_0, tick: 31}
  task_82: {agent: agent_3, tick: 744}
  task_83: {agent: agent_8, tick: 728}
  task_84: {agent: agent_5, tick: 499}
  task_85: {agent: agent_6, tick: 515}
  task_86: {agent: agent_3, tick: 597}
  task_87: {agent: agent_7, tick: 647}
  task_88: {agent: agent_3, tick: 496}
  task_89: {agent: agent_2, tick: 503}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_0, tick: 301}
  task_92: {agent: agent_3, tick: 854}
  task_93: {agent: agent_5, tick: 659}
  task_94: {agent: agent_5, tick: 766}
  task_95: {agent: agent_8, tick: 453}
  task_96: {agent: agent_1, tick: 315}
  task_97: {agent: agent_7, tick: 767}
  task_98: {agent: agent_5, tick: 282}
  task_99: {agent: agent_8, tick: 516}
wall_time_s: 0.370995901
