mission: problem_2
approach: planner
seed: 123004
makespan_ticks: 1116
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 193, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 641, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 885, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 606}
  task_1: {agent: agent_7, tick: 640}
  task_2: {agent: agent_6, tick: 413}
  task_3: {agent: agent_6, tick: 573}
  task_4: {agent: agent_1, tick: 482}
  task_5: {agent: agent_3, tick: 342}
  task_6: {agent: agent_7, tick: 379}
  task_7: {agent: agent_7, tick: 816}
  task_8: {agent: agent_9, tick: 346}
  task_9: {agent: agent_7, tick: 589}
  task_10: {agent: agent_9, tick: 386}
  task_11: {agent: agent_4, tick: 394}
  task_12: {agent: agent_0, tick: 799}
  task_13: {agent: agent_9, tick: 785}
  task_14: {agent: agent_6, tick: 607}
  task_15: {agent: agent_3, tick: 1059}
  task_16: {agent: agent_5, tick: 56}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_0, tick: 1042}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_6, tick: 91}
  task_21: {agent: agent_4, tick: 337}
  task_22: {agent: agent_0, tick: 512}
  task_23: {agent: agent_7, tick: 479}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_4, tick: 555}
  task_26: {agent: agent_0, tick: 334}
  task_27: {agent: agent_3, tick: 1079}
  task_28: {agent: agent_3, tick: 520}
  task_29: {agent: agent_8, tick: 518}
  task_30: {agent: agent_4, tick: 480}
  task_31: {agent: agent_0, tick: 1073}
  task_32: {agent: agent_3, tick: 1011}
  task_33: {agent: agent_6, tick: 792}
  task_34: {agent: agent_4, tick: 1089}
  task_35: {agent: agent_4, tick: 97}
  task_36: {agent: agent_4, tick: 1046}
  task_37: {agent: agent_0, tick: 134}
  task_38: {agent: agent_2, tick: 567}
  task_39: {agent: agent_2, tick: 874}
  task_40: {agent: agent_6, tick: 527}
  task_41: {agent: agent_1, tick: 833}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 874}
  task_44: {agent: agent_3, tick: 630}
  task_45: {agent: agent_6, tick: 879}
  task_46: {agent: agent_1, tick: 567}
  task_47: {agent: agent_0, tick: 88}
  task_48: {agent: agent_4, tick: 493}
  task_49: {agent: agent_4, tick: 820}
  task_50: {agent: agent_4, tick: 854}
  task_51: {agent: agent_9, tick: 603}
  task_52: {agent: agent_6, tick: 492}
  task_53: {agent: agent_3, tick: 84}
  task_54: {agent: agent_7, tick: 184}
  task_55: {agent: agent_3, tick: 420}
  task_56: {agent: agent_4, tick: 440}
  task_57: {agent: agent_6, tick: 1115}
  task_58: {agent: agent_8, tick: 412}
  task_59: {agent: agent_6, tick: 1084}
  task_60: {agent: agent_0, tick: 420}
  task_61: {agent: agent_9, tick: 194}
  task_62: {agent: agent_1, tick: 401}
  task_63: {agent: agent_1, tick: 336}
  task_64: {agent: agent_4, tick: 146}
  task_65: {agent: agent_2, tick: 451}
  task_66: {agent: agent_1, tick: 1053}
  task_67: {agent: agent_1, tick: 434}
  task_68: {agent: agent_1, tick: 538}
  task_69: {agent: agent_8, tick: 462}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 549}
  task_72: {agent: agent_1, tick: 102}
  task_73: {agent: agent_0, tick: 193}
  task_74: {agent: agent_3, tick: 140}
  task_75: {agent: agent_3, tick: 67}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_3, tick: 578}
  task_78: {agent: agent_2, tick: 821}
  task_79: {agent: agent_3, tick: 453}
  task_80: {agent: agent_8, tick: 169}
  task_81: {agent: agent_8, tick: 106}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_9, tick: 114}
  task_84: {agent: agent_2, tick: 391}
  task_85: {agent: agent_0, tick: 573}
  task_86: {agent: agent_5, tick: 112}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_2, tick: 500}
  task_89: {agent: agent_6, tick: 145}
  task_90: {agent: agent_4, tick: 625}
  task_91: {agent: agent_9, tick: 489}
  task_92: {agent: agent_9, tick: 880}
  task_93: {agent: agent_6, tick: 351}
  task_94: {agent: agent_3, tick: 180}
  task_95: {agent: agent_8, tick: 557}
  task_96: {agent: agent_7, tick: 1070}
  task_97: {agent: agent_1, tick: 622}
  task_98: {agent: agent_3, tick: 865}
  task_99: {agent: agent_5, tick: 171}
wall_time_s: 0.374254466
