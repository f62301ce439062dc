mission: problem_2
approach: planner
seed: 122026
makespan_ticks: 1019
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 181, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_4, tick: 577, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 665}
  task_1: {agent: agent_7, tick: 263}
  task_2: {agent: agent_3, tick: 135}
  task_3: {agent: agent_5, tick: 330}
  task_4: {agent: agent_7, tick: 475}
  task_5: {agent: agent_6, tick: 765}
  task_6: {agent: agent_9, tick: 97}
  task_7: {agent: agent_7, tick: 715}
  task_8: {agent: agent_8, tick: 153}
  task_9: {agent: agent_1, tick: 531}
  task_10: {agent: agent_0, tick: 760}
  task_11: {agent: agent_3, tick: 755}
  task_12: {agent: agent_0, tick: 143}
  task_13: {agent: agent_9, tick: 355}
  task_14: {agent: agent_5, tick: 364}
  task_15: {agent: agent_5, tick: 938}
  task_16: {agent: agent_5, tick: 407}
  task_17: {agent: agent_1, tick: 443}
  task_18: {agent: agent_0, tick: 557}
  task_19: {agent: agent_5, tick: 529}
  task_20: {agent: agent_0, tick: 399}
  task_21: {agent: agent_3, tick: 323}
  task_22: {agent: agent_6, tick: 707}
  task_23: {agent: agent_1, tick: 72}
  task_24: {agent: agent_1, tick: 354}
  task_25: {agent: agent_6, tick: 364}
  task_26: {agent: agent_0, tick: 310}
  task_27: {agent: agent_3, tick: 896}
  task_28: {agent: agent_6, tick: 72}
  task_29: {agent: agent_0, tick: 64}
  task_30: {agent: agent_3, tick: 265}
  task_31: {agent: agent_0, tick: 484}
  task_32: {agent: agent_3, tick: 911}
  task_33: {agent: agent_2, tick: 346}
  task_34: {agent: agent_3, tick: 101}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_3, tick: 380}
  task_37: {agent: agent_0, tick: 269}
  task_38: {agent: agent_5, tick: 448}
  task_39: {agent: agent_2, tick: 406}
  task_40: {agent: agent_6, tick: 950}
  task_41: {agent: agent_1, tick: 760}
  task_42: {agent: agent_5, tick: 165}
  task_43: {agent: agent_1, tick: 720}
  task_44: {agent: agent_3, tick: 475}
  task_45: {agent: agent_0, tick: 914}
  task_46: {agent: agent_9, tick: 395}
  task_47: {agent: agent_6, tick: 139}
  task_48: {agent: agent_6, tick: 473}
  task_49: {agent: agent_5, tick: 1018}
  task_50: {agent: agent_3, tick: 875}
  task_51: {agent: agent_9, tick: 423}
  task_52: {agent: agent_9, tick: 450}
  task_53: {agent: agent_6, tick: 784}
  task_54: {agent: agent_1, tick: 158}
  task_55: {agent: agent_3, tick: 684}
  task_56: {agent: agent_3, tick: 802}
  task_57: {agent: agent_2, tick: 530}
  task_58: {agent: agent_3, tick: 1015}
  task_59: {agent: agent_2, tick: 775}
  task_60: {agent: agent_6, tick: 542}
  task_61: {agent: agent_6, tick: 425}
  task_62: {agent: agent_7, tick: 91}
  task_63: {agent: agent_9, tick: 284}
  task_64: {agent: agent_2, tick: 674}
  task_65: {agent: agent_5, tick: 568}
  task_66: {agent: agent_7, tick: 525}
  task_67: {agent: agent_7, tick: 54}
  task_68: {agent: agent_7, tick: 304}
  task_69: {agent: agent_5, tick: 287}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 163}
  task_72: {agent: agent_9, tick: 679}
  task_73: {agent: agent_9, tick: 520}
  task_74: {agent: agent_4, tick: 287}
  task_75: {agent: agent_4, tick: 327}
  task_76: {agent: agent_4, tick: 410}
  task_77: {agent: agent_6, tick: 1018}
  task_78: {agent: agent_2, tick: 486}
  task_79: {agent: agent_3, tick: 528}
  task_80: {agent: agent_4, tick: 569}
  task_81: {agent: agent_0, tick: 955}
  task_82: {agent: agent_2, tick: 142}
  task_83: {agent: agent_0, tick: 811}
  task_84: {agent: agent_5, tick: 92}
  task_85: {agent: agent_9, tick: 832}
  task_86: {agent: agent_5, tick: 748}
  task_87: {agent: agent_7, tick: 796}
  task_88: {agent: agent_4, tick: 502}
  task_89: {agent: agent_6, tick: 891}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_4, tick: 108}
  task_92: {agent: agent_8, tick: 74}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_2, tick: 852}
  task_95: {agent: agent_5, tick: 707}
  task_96: {agent: agent_7, tick: 406}
  task_97: {agent: agent_9, tick: 770}
  task_98: {agent: agent_5, tick: 882}
  task_99: {agent: agent_5, tick: 806}
wall_time_s: 0.457077994
