mission: problem_2
approach: planner
seed: 122026
makespan_ticks: 919
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 181, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_4, tick: 527, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 565}
  task_1: {agent: agent_7, tick: 213}
  task_2: {agent: agent_3, tick: 135}
  task_3: {agent: agent_5, tick: 280}
  task_4: {agent: agent_7, tick: 425}
  task_5: {agent: agent_6, tick: 665}
  task_6: {agent: agent_9, tick: 97}
  task_7: {agent: agent_7, tick: 615}
  task_8: {agent: agent_8, tick: 153}
  task_9: {agent: agent_1, tick: 481}
  task_10: {agent: agent_0, tick: 660}
  task_11: {agent: agent_3, tick: 655}
  task_12: {agent: agent_0, tick: 143}
  task_13: {agent: agent_9, tick: 305}
  task_14: {agent: agent_5, tick: 314}
  task_15: {agent: agent_5, tick: 838}
  task_16: {agent: agent_5, tick: 357}
  task_17: {agent: agent_1, tick: 393}
  task_18: {agent: agent_0, tick: 507}
  task_19: {agent: agent_5, tick: 479}
  task_20: {agent: agent_0, tick: 349}
  task_21: {agent: agent_3, tick: 273}
  task_22: {agent: agent_6, tick: 607}
  task_23: {agent: agent_1, tick: 72}
  task_24: {agent: agent_1, tick: 304}
  task_25: {agent: agent_6, tick: 314}
  task_26: {agent: agent_0, tick: 260}
  task_27: {agent: agent_3, tick: 796}
  task_28: {agent: agent_6, tick: 72}
  task_29: {agent: agent_0, tick: 64}
  task_30: {agent: agent_3, tick: 215}
  task_31: {agent: agent_0, tick: 434}
  task_32: {agent: agent_3, tick: 811}
  task_33: {agent: agent_2, tick: 296}
  task_34: {agent: agent_3, tick: 101}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_3, tick: 330}
  task_37: {agent: agent_0, tick: 219}
  task_38: {agent: agent_5, tick: 398}
  task_39: {agent: agent_2, tick: 356}
  task_40: {agent: agent_6, tick: 850}
  task_41: {agent: agent_1, tick: 660}
  task_42: {agent: agent_5, tick: 165}
  task_43: {agent: agent_1, tick: 620}
  task_44: {agent: agent_3, tick: 425}
  task_45: {agent: agent_0, tick: 814}
  task_46: {agent: agent_9, tick: 345}
  task_47: {agent: agent_6, tick: 139}
  task_48: {agent: agent_6, tick: 423}
  task_49: {agent: agent_5, tick: 918}
  task_50: {agent: agent_3, tick: 775}
  task_51: {agent: agent_9, tick: 373}
  task_52: {agent: agent_9, tick: 400}
  task_53: {agent: agent_6, tick: 684}
  task_54: {agent: agent_1, tick: 158}
  task_55: {agent: agent_3, tick: 584}
  task_56: {agent: agent_3, tick: 702}
  task_57: {agent: agent_2, tick: 480}
  task_58: {agent: agent_3, tick: 915}
  task_59: {agent: agent_2, tick: 675}
  task_60: {agent: agent_6, tick: 492}
  task_61: {agent: agent_6, tick: 375}
  task_62: {agent: agent_7, tick: 91}
  task_63: {agent: agent_9, tick: 234}
  task_64: {agent: agent_2, tick: 574}
  task_65: {agent: agent_5, tick: 518}
  task_66: {agent: agent_7, tick: 475}
  task_67: {agent: agent_7, tick: 54}
  task_68: {agent: agent_7, tick: 254}
  task_69: {agent: agent_5, tick: 237}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 163}
  task_72: {agent: agent_9, tick: 579}
  task_73: {agent: agent_9, tick: 470}
  task_74: {agent: agent_4, tick: 237}
  task_75: {agent: agent_4, tick: 277}
  task_76: {agent: agent_4, tick: 360}
  task_77: {agent: agent_6, tick: 918}
  task_78: {agent: agent_2, tick: 436}
  task_79: {agent: agent_3, tick: 478}
  task_80: {agent: agent_4, tick: 519}
  task_81: {agent: agent_0, tick: 855}
  task_82: {agent: agent_2, tick: 142}
  task_83: {agent: agent_0, tick: 711}
  task_84: {agent: agent_5, tick: 92}
  task_85: {agent: agent_9, tick: 732}
  task_86: {agent: agent_5, tick: 648}
  task_87: {agent: agent_7, tick: 696}
  task_88: {agent: agent_4, tick: 452}
  task_89: {agent: agent_6, tick: 791}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_4, tick: 108}
  task_92: {agent: agent_8, tick: 74}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_2, tick: 752}
  task_95: {agent: agent_5, tick: 607}
  task_96: {agent: agent_7, tick: 356}
  task_97: {agent: agent_9, tick: 670}
  task_98: {agent: agent_5, tick: 782}
  task_99: {agent: agent_5, tick: 706}
wall_time_s: 0.306598579
