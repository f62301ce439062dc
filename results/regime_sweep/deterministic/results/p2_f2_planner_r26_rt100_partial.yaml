mission: problem_2
approach: planner
seed: 122026
makespan_ticks: 926
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 181, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_4, tick: 610, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 350}
  task_1: {agent: agent_9, tick: 385}
  task_2: {agent: agent_3, tick: 135}
  task_3: {agent: agent_5, tick: 607}
  task_4: {agent: agent_7, tick: 796}
  task_5: {agent: agent_2, tick: 606}
  task_6: {agent: agent_9, tick: 97}
  task_7: {agent: agent_7, tick: 360}
  task_8: {agent: agent_8, tick: 153}
  task_9: {agent: agent_1, tick: 421}
  task_10: {agent: agent_9, tick: 764}
  task_11: {agent: agent_3, tick: 544}
  task_12: {agent: agent_0, tick: 143}
  task_13: {agent: agent_3, tick: 575}
  task_14: {agent: agent_5, tick: 541}
  task_15: {agent: agent_3, tick: 856}
  task_16: {agent: agent_8, tick: 542}
  task_17: {agent: agent_9, tick: 514}
  task_18: {agent: agent_4, tick: 385}
  task_19: {agent: agent_5, tick: 903}
  task_20: {agent: agent_0, tick: 576}
  task_21: {agent: agent_3, tick: 754}
  task_22: {agent: agent_4, tick: 443}
  task_23: {agent: agent_1, tick: 72}
  task_24: {agent: agent_7, tick: 492}
  task_25: {agent: agent_2, tick: 908}
  task_26: {agent: agent_6, tick: 430}
  task_27: {agent: agent_8, tick: 359}
  task_28: {agent: agent_6, tick: 72}
  task_29: {agent: agent_0, tick: 64}
  task_30: {agent: agent_2, tick: 842}
  task_31: {agent: agent_1, tick: 492}
  task_32: {agent: agent_3, tick: 808}
  task_33: {agent: agent_2, tick: 386}
  task_34: {agent: agent_3, tick: 101}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_4, tick: 324}
  task_37: {agent: agent_0, tick: 309}
  task_38: {agent: agent_6, tick: 809}
  task_39: {agent: agent_6, tick: 310}
  task_40: {agent: agent_6, tick: 861}
  task_41: {agent: agent_1, tick: 315}
  task_42: {agent: agent_5, tick: 165}
  task_43: {agent: agent_0, tick: 753}
  task_44: {agent: agent_8, tick: 921}
  task_45: {agent: agent_0, tick: 923}
  task_46: {agent: agent_9, tick: 354}
  task_47: {agent: agent_6, tick: 139}
  task_48: {agent: agent_4, tick: 597}
  task_49: {agent: agent_8, tick: 327}
  task_50: {agent: agent_8, tick: 394}
  task_51: {agent: agent_0, tick: 364}
  task_52: {agent: agent_0, tick: 345}
  task_53: {agent: agent_3, tick: 436}
  task_54: {agent: agent_1, tick: 158}
  task_55: {agent: agent_3, tick: 370}
  task_56: {agent: agent_4, tick: 565}
  task_57: {agent: agent_2, tick: 514}
  task_58: {agent: agent_8, tick: 757}
  task_59: {agent: agent_6, tick: 925}
  task_60: {agent: agent_0, tick: 483}
  task_61: {agent: agent_4, tick: 923}
  task_62: {agent: agent_7, tick: 91}
  task_63: {agent: agent_7, tick: 753}
  task_64: {agent: agent_2, tick: 797}
  task_65: {agent: agent_6, tick: 573}
  task_66: {agent: agent_9, tick: 458}
  task_67: {agent: agent_7, tick: 54}
  task_68: {agent: agent_9, tick: 574}
  task_69: {agent: agent_5, tick: 744}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 163}
  task_72: {agent: agent_0, tick: 408}
  task_73: {agent: agent_6, tick: 390}
  task_74: {agent: agent_3, tick: 492}
  task_75: {agent: agent_3, tick: 420}
  task_76: {agent: agent_8, tick: 477}
  task_77: {agent: agent_6, tick: 503}
  task_78: {agent: agent_2, tick: 470}
  task_79: {agent: agent_5, tick: 569}
  task_80: {agent: agent_5, tick: 430}
  task_81: {agent: agent_6, tick: 599}
  task_82: {agent: agent_2, tick: 142}
  task_83: {agent: agent_4, tick: 843}
  task_84: {agent: agent_5, tick: 92}
  task_85: {agent: agent_4, tick: 505}
  task_86: {agent: agent_5, tick: 487}
  task_87: {agent: agent_0, tick: 832}
  task_88: {agent: agent_6, tick: 742}
  task_89: {agent: agent_4, tick: 803}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_4, tick: 108}
  task_92: {agent: agent_8, tick: 74}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_2, tick: 752}
  task_95: {agent: agent_8, tick: 833}
  task_96: {agent: agent_1, tick: 788}
  task_97: {agent: agent_1, tick: 886}
  task_98: {agent: agent_3, tick: 924}
  task_99: {agent: agent_5, tick: 828}
wall_time_s: 0.390601093
