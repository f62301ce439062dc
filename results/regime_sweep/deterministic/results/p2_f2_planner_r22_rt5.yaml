mission: problem_2
approach: planner
seed: 122022
makespan_ticks: 829
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 186, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 343, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 823}
  task_1: {agent: agent_0, tick: 168}
  task_2: {agent: agent_2, tick: 511}
  task_3: {agent: agent_5, tick: 44}
  task_4: {agent: agent_7, tick: 163}
  task_5: {agent: agent_5, tick: 570}
  task_6: {agent: agent_1, tick: 416}
  task_7: {agent: agent_1, tick: 142}
  task_8: {agent: agent_0, tick: 265}
  task_9: {agent: agent_7, tick: 104}
  task_10: {agent: agent_1, tick: 610}
  task_11: {agent: agent_3, tick: 152}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_4, tick: 723}
  task_14: {agent: agent_6, tick: 233}
  task_15: {agent: agent_3, tick: 627}
  task_16: {agent: agent_4, tick: 178}
  task_17: {agent: agent_7, tick: 539}
  task_18: {agent: agent_9, tick: 766}
  task_19: {agent: agent_5, tick: 274}
  task_20: {agent: agent_6, tick: 124}
  task_21: {agent: agent_4, tick: 827}
  task_22: {agent: agent_9, tick: 701}
  task_23: {agent: agent_1, tick: 755}
  task_24: {agent: agent_9, tick: 264}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_9, tick: 588}
  task_27: {agent: agent_5, tick: 751}
  task_28: {agent: agent_6, tick: 578}
  task_29: {agent: agent_9, tick: 504}
  task_30: {agent: agent_6, tick: 773}
  task_31: {agent: agent_7, tick: 284}
  task_32: {agent: agent_3, tick: 828}
  task_33: {agent: agent_3, tick: 335}
  task_34: {agent: agent_8, tick: 128}
  task_35: {agent: agent_4, tick: 47}
  task_36: {agent: agent_5, tick: 604}
  task_37: {agent: agent_4, tick: 620}
  task_38: {agent: agent_6, tick: 66}
  task_39: {agent: agent_3, tick: 414}
  task_40: {agent: agent_6, tick: 511}
  task_41: {agent: agent_0, tick: 66}
  task_42: {agent: agent_2, tick: 753}
  task_43: {agent: agent_1, tick: 106}
  task_44: {agent: agent_4, tick: 501}
  task_45: {agent: agent_4, tick: 427}
  task_46: {agent: agent_7, tick: 471}
  task_47: {agent: agent_4, tick: 573}
  task_48: {agent: agent_0, tick: 138}
  task_49: {agent: agent_3, tick: 791}
  task_50: {agent: agent_5, tick: 730}
  task_51: {agent: agent_9, tick: 135}
  task_52: {agent: agent_9, tick: 116}
  task_53: {agent: agent_4, tick: 679}
  task_54: {agent: agent_9, tick: 71}
  task_55: {agent: agent_4, tick: 109}
  task_56: {agent: agent_4, tick: 772}
  task_57: {agent: agent_6, tick: 413}
  task_58: {agent: agent_3, tick: 270}
  task_59: {agent: agent_2, tick: 337}
  task_60: {agent: agent_9, tick: 337}
  task_61: {agent: agent_3, tick: 734}
  task_62: {agent: agent_7, tick: 793}
  task_63: {agent: agent_1, tick: 549}
  task_64: {agent: agent_2, tick: 577}
  task_65: {agent: agent_4, tick: 340}
  task_66: {agent: agent_7, tick: 398}
  task_67: {agent: agent_7, tick: 826}
  task_68: {agent: agent_1, tick: 460}
  task_69: {agent: agent_5, tick: 142}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_0, tick: 338}
  task_72: {agent: agent_1, tick: 338}
  task_73: {agent: agent_6, tick: 470}
  task_74: {agent: agent_3, tick: 100}
  task_75: {agent: agent_5, tick: 509}
  task_76: {agent: agent_5, tick: 109}
  task_77: {agent: agent_2, tick: 255}
  task_78: {agent: agent_2, tick: 420}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_4, tick: 295}
  task_81: {agent: agent_0, tick: 31}
  task_82: {agent: agent_2, tick: 688}
  task_83: {agent: agent_6, tick: 709}
  task_84: {agent: agent_2, tick: 816}
  task_85: {agent: agent_9, tick: 828}
  task_86: {agent: agent_3, tick: 491}
  task_87: {agent: agent_7, tick: 727}
  task_88: {agent: agent_6, tick: 647}
  task_89: {agent: agent_6, tick: 290}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 417}
  task_92: {agent: agent_3, tick: 663}
  task_93: {agent: agent_6, tick: 808}
  task_94: {agent: agent_5, tick: 652}
  task_95: {agent: agent_5, tick: 308}
  task_96: {agent: agent_1, tick: 280}
  task_97: {agent: agent_7, tick: 627}
  task_98: {agent: agent_3, tick: 571}
  task_99: {agent: agent_5, tick: 401}
wall_time_s: 0.44208683
