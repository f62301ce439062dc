mission: problem_2
approach: planner
seed: 122002
makespan_ticks: 744
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 181, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_9, tick: 586, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 485}
  task_1: {agent: agent_1, tick: 161}
  task_2: {agent: agent_4, tick: 296}
  task_3: {agent: agent_5, tick: 131}
  task_4: {agent: agent_9, tick: 270}
  task_5: {agent: agent_4, tick: 395}
  task_6: {agent: agent_7, tick: 496}
  task_7: {agent: agent_7, tick: 134}
  task_8: {agent: agent_3, tick: 731}
  task_9: {agent: agent_1, tick: 270}
  task_10: {agent: agent_7, tick: 326}
  task_11: {agent: agent_8, tick: 432}
  task_12: {agent: agent_6, tick: 139}
  task_13: {agent: agent_4, tick: 570}
  task_14: {agent: agent_6, tick: 350}
  task_15: {agent: agent_8, tick: 658}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_5, tick: 419}
  task_18: {agent: agent_4, tick: 161}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_0, tick: 674}
  task_21: {agent: agent_8, tick: 534}
  task_22: {agent: agent_9, tick: 427}
  task_23: {agent: agent_1, tick: 400}
  task_24: {agent: agent_1, tick: 700}
  task_25: {agent: agent_6, tick: 660}
  task_26: {agent: agent_0, tick: 743}
  task_27: {agent: agent_4, tick: 660}
  task_28: {agent: agent_2, tick: 280}
  task_29: {agent: agent_8, tick: 741}
  task_30: {agent: agent_2, tick: 462}
  task_31: {agent: agent_1, tick: 440}
  task_32: {agent: agent_5, tick: 448}
  task_33: {agent: agent_2, tick: 351}
  task_34: {agent: agent_4, tick: 438}
  task_35: {agent: agent_3, tick: 376}
  task_36: {agent: agent_4, tick: 338}
  task_37: {agent: agent_3, tick: 278}
  task_38: {agent: agent_6, tick: 390}
  task_39: {agent: agent_6, tick: 89}
  task_40: {agent: agent_6, tick: 441}
  task_41: {agent: agent_0, tick: 99}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_1, tick: 567}
  task_44: {agent: agent_3, tick: 237}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_0, tick: 220}
  task_47: {agent: agent_3, tick: 180}
  task_48: {agent: agent_9, tick: 161}
  task_49: {agent: agent_3, tick: 676}
  task_50: {agent: agent_4, tick: 638}
  task_51: {agent: agent_0, tick: 163}
  task_52: {agent: agent_9, tick: 44}
  task_53: {agent: agent_0, tick: 301}
  task_54: {agent: agent_9, tick: 639}
  task_55: {agent: agent_5, tick: 60}
  task_56: {agent: agent_8, tick: 479}
  task_57: {agent: agent_6, tick: 232}
  task_58: {agent: agent_5, tick: 348}
  task_59: {agent: agent_6, tick: 296}
  task_60: {agent: agent_9, tick: 336}
  task_61: {agent: agent_4, tick: 727}
  task_62: {agent: agent_7, tick: 48}
  task_63: {agent: agent_1, tick: 110}
  task_64: {agent: agent_6, tick: 524}
  task_65: {agent: agent_2, tick: 674}
  task_66: {agent: agent_7, tick: 686}
  task_67: {agent: agent_7, tick: 81}
  task_68: {agent: agent_9, tick: 239}
  task_69: {agent: agent_8, tick: 106}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_0, tick: 493}
  task_72: {agent: agent_8, tick: 129}
  task_73: {agent: agent_9, tick: 533}
  task_74: {agent: agent_4, tick: 533}
  task_75: {agent: agent_3, tick: 353}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_3, tick: 113}
  task_78: {agent: agent_5, tick: 274}
  task_79: {agent: agent_5, tick: 93}
  task_80: {agent: agent_5, tick: 731}
  task_81: {agent: agent_0, tick: 569}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_0, tick: 437}
  task_84: {agent: agent_2, tick: 562}
  task_85: {agent: agent_4, tick: 270}
  task_86: {agent: agent_8, tick: 272}
  task_87: {agent: agent_7, tick: 435}
  task_88: {agent: agent_2, tick: 724}
  task_89: {agent: agent_5, tick: 529}
  task_90: {agent: agent_6, tick: 730}
  task_91: {agent: agent_9, tick: 141}
  task_92: {agent: agent_0, tick: 414}
  task_93: {agent: agent_2, tick: 432}
  task_94: {agent: agent_4, tick: 482}
  task_95: {agent: agent_8, tick: 303}
  task_96: {agent: agent_9, tick: 694}
  task_97: {agent: agent_0, tick: 274}
  task_98: {agent: agent_3, tick: 534}
  task_99: {agent: agent_5, tick: 649}
wall_time_s: 0.380262733
