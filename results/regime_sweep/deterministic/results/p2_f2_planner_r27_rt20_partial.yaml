mission: problem_2
approach: planner
seed: 122027
makespan_ticks: 712
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 157, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_6, tick: 373, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 654}
  task_1: {agent: agent_7, tick: 495}
  task_2: {agent: agent_5, tick: 711}
  task_3: {agent: agent_2, tick: 336}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_5, tick: 675}
  task_6: {agent: agent_1, tick: 311}
  task_7: {agent: agent_0, tick: 236}
  task_8: {agent: agent_9, tick: 545}
  task_9: {agent: agent_9, tick: 594}
  task_10: {agent: agent_9, tick: 492}
  task_11: {agent: agent_5, tick: 538}
  task_12: {agent: agent_0, tick: 321}
  task_13: {agent: agent_6, tick: 422}
  task_14: {agent: agent_2, tick: 301}
  task_15: {agent: agent_8, tick: 261}
  task_16: {agent: agent_4, tick: 558}
  task_17: {agent: agent_7, tick: 556}
  task_18: {agent: agent_6, tick: 573}
  task_19: {agent: agent_4, tick: 352}
  task_20: {agent: agent_8, tick: 117}
  task_21: {agent: agent_5, tick: 482}
  task_22: {agent: agent_6, tick: 509}
  task_23: {agent: agent_7, tick: 229}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_6, tick: 262}
  task_26: {agent: agent_4, tick: 87}
  task_27: {agent: agent_8, tick: 281}
  task_28: {agent: agent_4, tick: 504}
  task_29: {agent: agent_6, tick: 70}
  task_30: {agent: agent_4, tick: 711}
  task_31: {agent: agent_1, tick: 115}
  task_32: {agent: agent_4, tick: 657}
  task_33: {agent: agent_3, tick: 559}
  task_34: {agent: agent_5, tick: 620}
  task_35: {agent: agent_3, tick: 148}
  task_36: {agent: agent_5, tick: 577}
  task_37: {agent: agent_0, tick: 469}
  task_38: {agent: agent_2, tick: 709}
  task_39: {agent: agent_2, tick: 584}
  task_40: {agent: agent_4, tick: 210}
  task_41: {agent: agent_1, tick: 478}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_1, tick: 542}
  task_44: {agent: agent_3, tick: 481}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_0, tick: 544}
  task_47: {agent: agent_0, tick: 138}
  task_48: {agent: agent_9, tick: 628}
  task_49: {agent: agent_8, tick: 353}
  task_50: {agent: agent_8, tick: 412}
  task_51: {agent: agent_0, tick: 506}
  task_52: {agent: agent_9, tick: 334}
  task_53: {agent: agent_9, tick: 203}
  task_54: {agent: agent_7, tick: 632}
  task_55: {agent: agent_3, tick: 232}
  task_56: {agent: agent_5, tick: 426}
  task_57: {agent: agent_4, tick: 124}
  task_58: {agent: agent_3, tick: 62}
  task_59: {agent: agent_2, tick: 450}
  task_60: {agent: agent_0, tick: 591}
  task_61: {agent: agent_6, tick: 704}
  task_62: {agent: agent_0, tick: 710}
  task_63: {agent: agent_7, tick: 444}
  task_64: {agent: agent_5, tick: 344}
  task_65: {agent: agent_6, tick: 117}
  task_66: {agent: agent_7, tick: 332}
  task_67: {agent: agent_0, tick: 673}
  task_68: {agent: agent_1, tick: 637}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_4, tick: 449}
  task_71: {agent: agent_6, tick: 322}
  task_72: {agent: agent_7, tick: 586}
  task_73: {agent: agent_9, tick: 297}
  task_74: {agent: agent_3, tick: 298}
  task_75: {agent: agent_3, tick: 124}
  task_76: {agent: agent_4, tick: 629}
  task_77: {agent: agent_2, tick: 665}
  task_78: {agent: agent_2, tick: 531}
  task_79: {agent: agent_5, tick: 265}
  task_80: {agent: agent_8, tick: 604}
  task_81: {agent: agent_8, tick: 541}
  task_82: {agent: agent_6, tick: 217}
  task_83: {agent: agent_8, tick: 698}
  task_84: {agent: agent_2, tick: 239}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_5, tick: 212}
  task_87: {agent: agent_1, tick: 249}
  task_88: {agent: agent_5, tick: 148}
  task_89: {agent: agent_3, tick: 634}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 701}
  task_92: {agent: agent_8, tick: 475}
  task_93: {agent: agent_6, tick: 366}
  task_94: {agent: agent_3, tick: 338}
  task_95: {agent: agent_4, tick: 279}
  task_96: {agent: agent_7, tick: 688}
  task_97: {agent: agent_1, tick: 699}
  task_98: {agent: agent_3, tick: 707}
  task_99: {agent: agent_5, tick: 99}
wall_time_s: 0.313022453
