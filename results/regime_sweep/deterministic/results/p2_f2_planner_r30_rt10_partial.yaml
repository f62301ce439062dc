mission: problem_2
approach: planner
seed: 122030
makespan_ticks: 739
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 375, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_3, tick: 515, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 132}
  task_1: {agent: agent_9, tick: 333}
  task_2: {agent: agent_2, tick: 372}
  task_3: {agent: agent_2, tick: 627}
  task_4: {agent: agent_0, tick: 259}
  task_5: {agent: agent_2, tick: 336}
  task_6: {agent: agent_1, tick: 432}
  task_7: {agent: agent_9, tick: 553}
  task_8: {agent: agent_4, tick: 309}
  task_9: {agent: agent_7, tick: 158}
  task_10: {agent: agent_7, tick: 109}
  task_11: {agent: agent_4, tick: 513}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_8, tick: 480}
  task_14: {agent: agent_2, tick: 131}
  task_15: {agent: agent_5, tick: 562}
  task_16: {agent: agent_8, tick: 78}
  task_17: {agent: agent_1, tick: 331}
  task_18: {agent: agent_0, tick: 641}
  task_19: {agent: agent_5, tick: 697}
  task_20: {agent: agent_9, tick: 124}
  task_21: {agent: agent_3, tick: 726}
  task_22: {agent: agent_0, tick: 576}
  task_23: {agent: agent_1, tick: 671}
  task_24: {agent: agent_1, tick: 598}
  task_25: {agent: agent_4, tick: 62}
  task_26: {agent: agent_0, tick: 738}
  task_27: {agent: agent_5, tick: 60}
  task_28: {agent: agent_4, tick: 643}
  task_29: {agent: agent_6, tick: 567}
  task_30: {agent: agent_4, tick: 446}
  task_31: {agent: agent_7, tick: 425}
  task_32: {agent: agent_4, tick: 24}
  task_33: {agent: agent_6, tick: 151}
  task_34: {agent: agent_3, tick: 619}
  task_35: {agent: agent_3, tick: 267}
  task_36: {agent: agent_3, tick: 651}
  task_37: {agent: agent_8, tick: 295}
  task_38: {agent: agent_2, tick: 95}
  task_39: {agent: agent_6, tick: 657}
  task_40: {agent: agent_2, tick: 177}
  task_41: {agent: agent_8, tick: 726}
  task_42: {agent: agent_2, tick: 733}
  task_43: {agent: agent_7, tick: 289}
  task_44: {agent: agent_8, tick: 254}
  task_45: {agent: agent_3, tick: 90}
  task_46: {agent: agent_1, tick: 176}
  task_47: {agent: agent_4, tick: 711}
  task_48: {agent: agent_4, tick: 389}
  task_49: {agent: agent_4, tick: 198}
  task_50: {agent: agent_4, tick: 346}
  task_51: {agent: agent_0, tick: 347}
  task_52: {agent: agent_3, tick: 512}
  task_53: {agent: agent_3, tick: 575}
  task_54: {agent: agent_0, tick: 59}
  task_55: {agent: agent_3, tick: 482}
  task_56: {agent: agent_8, tick: 558}
  task_57: {agent: agent_2, tick: 569}
  task_58: {agent: agent_8, tick: 149}
  task_59: {agent: agent_2, tick: 242}
  task_60: {agent: agent_6, tick: 230}
  task_61: {agent: agent_4, tick: 255}
  task_62: {agent: agent_8, tick: 698}
  task_63: {agent: agent_9, tick: 224}
  task_64: {agent: agent_2, tick: 447}
  task_65: {agent: agent_6, tick: 441}
  task_66: {agent: agent_0, tick: 139}
  task_67: {agent: agent_7, tick: 677}
  task_68: {agent: agent_9, tick: 452}
  task_69: {agent: agent_8, tick: 641}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_6, tick: 305}
  task_72: {agent: agent_0, tick: 98}
  task_73: {agent: agent_8, tick: 211}
  task_74: {agent: agent_3, tick: 319}
  task_75: {agent: agent_3, tick: 415}
  task_76: {agent: agent_8, tick: 428}
  task_77: {agent: agent_6, tick: 87}
  task_78: {agent: agent_6, tick: 737}
  task_79: {agent: agent_8, tick: 328}
  task_80: {agent: agent_5, tick: 342}
  task_81: {agent: agent_6, tick: 466}
  task_82: {agent: agent_5, tick: 614}
  task_83: {agent: agent_0, tick: 288}
  task_84: {agent: agent_6, tick: 372}
  task_85: {agent: agent_0, tick: 475}
  task_86: {agent: agent_3, tick: 121}
  task_87: {agent: agent_7, tick: 611}
  task_88: {agent: agent_5, tick: 275}
  task_89: {agent: agent_5, tick: 209}
  task_90: {agent: agent_4, tick: 132}
  task_91: {agent: agent_9, tick: 317}
  task_92: {agent: agent_0, tick: 217}
  task_93: {agent: agent_4, tick: 416}
  task_94: {agent: agent_3, tick: 359}
  task_95: {agent: agent_5, tick: 732}
  task_96: {agent: agent_1, tick: 92}
  task_97: {agent: agent_1, tick: 231}
  task_98: {agent: agent_5, tick: 443}
  task_99: {agent: agent_3, tick: 180}
wall_time_s: 0.307013464
