mission: problem_2
approach: adaptive
seed: 122014
makespan_ticks: 675
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 373, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_1, tick: 611, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 36}
  task_1: {agent: agent_1, tick: 213}
  task_2: {agent: agent_5, tick: 418}
  task_3: {agent: agent_2, tick: 90}
  task_4: {agent: agent_0, tick: 220}
  task_5: {agent: agent_2, tick: 507}
  task_6: {agent: agent_7, tick: 195}
  task_7: {agent: agent_7, tick: 325}
  task_8: {agent: agent_0, tick: 364}
  task_9: {agent: agent_1, tick: 162}
  task_10: {agent: agent_1, tick: 113}
  task_11: {agent: agent_3, tick: 124}
  task_12: {agent: agent_3, tick: 564}
  task_13: {agent: agent_9, tick: 565}
  task_14: {agent: agent_6, tick: 200}
  task_15: {agent: agent_8, tick: 229}
  task_16: {agent: agent_8, tick: 405}
  task_17: {agent: agent_0, tick: 209}
  task_18: {agent: agent_9, tick: 305}
  task_19: {agent: agent_8, tick: 113}
  task_20: {agent: agent_0, tick: 79}
  task_21: {agent: agent_5, tick: 342}
  task_22: {agent: agent_9, tick: 152}
  task_23: {agent: agent_7, tick: 519}
  task_24: {agent: agent_1, tick: 315}
  task_25: {agent: agent_6, tick: 530}
  task_26: {agent: agent_9, tick: 39}
  task_27: {agent: agent_8, tick: 249}
  task_28: {agent: agent_6, tick: 122}
  task_29: {agent: agent_0, tick: 156}
  task_30: {agent: agent_2, tick: 568}
  task_31: {agent: agent_7, tick: 560}
  task_32: {agent: agent_4, tick: 162}
  task_33: {agent: agent_2, tick: 220}
  task_34: {agent: agent_5, tick: 504}
  task_35: {agent: agent_5, tick: 569}
  task_36: {agent: agent_5, tick: 461}
  task_37: {agent: agent_9, tick: 674}
  task_38: {agent: agent_6, tick: 164}
  task_39: {agent: agent_4, tick: 530}
  task_40: {agent: agent_3, tick: 450}
  task_41: {agent: agent_7, tick: 297}
  task_42: {agent: agent_6, tick: 405}
  task_43: {agent: agent_7, tick: 382}
  task_44: {agent: agent_4, tick: 562}
  task_45: {agent: agent_6, tick: 51}
  task_46: {agent: agent_8, tick: 517}
  task_47: {agent: agent_4, tick: 482}
  task_48: {agent: agent_9, tick: 535}
  task_49: {agent: agent_4, tick: 125}
  task_50: {agent: agent_8, tick: 284}
  task_51: {agent: agent_3, tick: 306}
  task_52: {agent: agent_3, tick: 333}
  task_53: {agent: agent_9, tick: 605}
  task_54: {agent: agent_1, tick: 384}
  task_55: {agent: agent_3, tick: 293}
  task_56: {agent: agent_5, tick: 386}
  task_57: {agent: agent_2, tick: 348}
  task_58: {agent: agent_3, tick: 416}
  task_59: {agent: agent_2, tick: 413}
  task_60: {agent: agent_8, tick: 563}
  task_61: {agent: agent_6, tick: 655}
  task_62: {agent: agent_7, tick: 268}
  task_63: {agent: agent_9, tick: 489}
  task_64: {agent: agent_3, tick: 172}
  task_65: {agent: agent_5, tick: 205}
  task_66: {agent: agent_1, tick: 443}
  task_67: {agent: agent_1, tick: 495}
  task_68: {agent: agent_8, tick: 652}
  task_69: {agent: agent_8, tick: 350}
  task_70: {agent: agent_6, tick: 66}
  task_71: {agent: agent_0, tick: 283}
  task_72: {agent: agent_0, tick: 99}
  task_73: {agent: agent_3, tick: 514}
  task_74: {agent: agent_3, tick: 225}
  task_75: {agent: agent_5, tick: 546}
  task_76: {agent: agent_8, tick: 475}
  task_77: {agent: agent_2, tick: 157}
  task_78: {agent: agent_2, tick: 304}
  task_79: {agent: agent_3, tick: 355}
  task_80: {agent: agent_5, tick: 160}
  task_81: {agent: agent_4, tick: 355}
  task_82: {agent: agent_6, tick: 451}
  task_83: {agent: agent_4, tick: 181}
  task_84: {agent: agent_6, tick: 332}
  task_85: {agent: agent_9, tick: 239}
  task_86: {agent: agent_4, tick: 260}
  task_87: {agent: agent_1, tick: 587}
  task_88: {agent: agent_5, tick: 94}
  task_89: {agent: agent_6, tick: 256}
  task_90: {agent: agent_6, tick: 600}
  task_91: {agent: agent_9, tick: 410}
  task_92: {agent: agent_6, tick: 498}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_3, tick: 76}
  task_95: {agent: agent_4, tick: 389}
  task_96: {agent: agent_7, tick: 87}
  task_97: {agent: agent_9, tick: 178}
  task_98: {agent: agent_8, tick: 174}
  task_99: {agent: agent_4, tick: 318}
wall_time_s: 0.130180575
