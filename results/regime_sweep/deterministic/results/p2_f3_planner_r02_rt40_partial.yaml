mission: problem_2
approach: planner
seed: 123002
makespan_ticks: 848
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 176, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_3, tick: 315, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_8, tick: 680, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 803}
  task_1: {agent: agent_1, tick: 508}
  task_2: {agent: agent_2, tick: 847}
  task_3: {agent: agent_6, tick: 396}
  task_4: {agent: agent_7, tick: 511}
  task_5: {agent: agent_2, tick: 604}
  task_6: {agent: agent_7, tick: 306}
  task_7: {agent: agent_1, tick: 586}
  task_8: {agent: agent_0, tick: 264}
  task_9: {agent: agent_9, tick: 558}
  task_10: {agent: agent_7, tick: 604}
  task_11: {agent: agent_4, tick: 413}
  task_12: {agent: agent_8, tick: 820}
  task_13: {agent: agent_4, tick: 298}
  task_14: {agent: agent_2, tick: 243}
  task_15: {agent: agent_4, tick: 119}
  task_16: {agent: agent_8, tick: 544}
  task_17: {agent: agent_1, tick: 166}
  task_18: {agent: agent_4, tick: 539}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_8, tick: 498}
  task_21: {agent: agent_3, tick: 435}
  task_22: {agent: agent_0, tick: 658}
  task_23: {agent: agent_1, tick: 447}
  task_24: {agent: agent_7, tick: 452}
  task_25: {agent: agent_6, tick: 95}
  task_26: {agent: agent_3, tick: 148}
  task_27: {agent: agent_4, tick: 139}
  task_28: {agent: agent_5, tick: 508}
  task_29: {agent: agent_8, tick: 429}
  task_30: {agent: agent_4, tick: 267}
  task_31: {agent: agent_1, tick: 305}
  task_32: {agent: agent_3, tick: 570}
  task_33: {agent: agent_6, tick: 842}
  task_34: {agent: agent_4, tick: 768}
  task_35: {agent: agent_5, tick: 666}
  task_36: {agent: agent_4, tick: 639}
  task_37: {agent: agent_3, tick: 108}
  task_38: {agent: agent_5, tick: 456}
  task_39: {agent: agent_2, tick: 419}
  task_40: {agent: agent_3, tick: 37}
  task_41: {agent: agent_9, tick: 676}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_9, tick: 279}
  task_44: {agent: agent_5, tick: 842}
  task_45: {agent: agent_9, tick: 148}
  task_46: {agent: agent_1, tick: 265}
  task_47: {agent: agent_9, tick: 69}
  task_48: {agent: agent_4, tick: 243}
  task_49: {agent: agent_3, tick: 533}
  task_50: {agent: agent_4, tick: 174}
  task_51: {agent: agent_8, tick: 617}
  task_52: {agent: agent_8, tick: 644}
  task_53: {agent: agent_4, tick: 662}
  task_54: {agent: agent_7, tick: 53}
  task_55: {agent: agent_5, tick: 635}
  task_56: {agent: agent_4, tick: 460}
  task_57: {agent: agent_3, tick: 75}
  task_58: {agent: agent_5, tick: 143}
  task_59: {agent: agent_5, tick: 92}
  task_60: {agent: agent_0, tick: 567}
  task_61: {agent: agent_0, tick: 126}
  task_62: {agent: agent_1, tick: 625}
  task_63: {agent: agent_9, tick: 495}
  task_64: {agent: agent_5, tick: 298}
  task_65: {agent: agent_6, tick: 538}
  task_66: {agent: agent_9, tick: 401}
  task_67: {agent: agent_9, tick: 636}
  task_68: {agent: agent_1, tick: 54}
  task_69: {agent: agent_8, tick: 577}
  task_70: {agent: agent_5, tick: 531}
  task_71: {agent: agent_0, tick: 492}
  task_72: {agent: agent_7, tick: 809}
  task_73: {agent: agent_8, tick: 770}
  task_74: {agent: agent_4, tick: 827}
  task_75: {agent: agent_5, tick: 761}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_2, tick: 308}
  task_78: {agent: agent_2, tick: 499}
  task_79: {agent: agent_5, tick: 20}
  task_80: {agent: agent_8, tick: 304}
  task_81: {agent: agent_6, tick: 500}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_6, tick: 637}
  task_84: {agent: agent_6, tick: 622}
  task_85: {agent: agent_4, tick: 602}
  task_86: {agent: agent_8, tick: 173}
  task_87: {agent: agent_1, tick: 121}
  task_88: {agent: agent_6, tick: 476}
  task_89: {agent: agent_6, tick: 308}
  task_90: {agent: agent_6, tick: 165}
  task_91: {agent: agent_0, tick: 433}
  task_92: {agent: agent_0, tick: 836}
  task_93: {agent: agent_2, tick: 785}
  task_94: {agent: agent_2, tick: 652}
  task_95: {agent: agent_3, tick: 642}
  task_96: {agent: agent_7, tick: 109}
  task_97: {agent: agent_1, tick: 383}
  task_98: {agent: agent_3, tick: 769}
  task_99: {agent: agent_8, tick: 140}
wall_time_s: 0.503136739
