mission: problem_2
approach: planner
seed: 122026
makespan_ticks: 736
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 181, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_4, tick: 512, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 252}
  task_1: {agent: agent_9, tick: 287}
  task_2: {agent: agent_3, tick: 135}
  task_3: {agent: agent_5, tick: 509}
  task_4: {agent: agent_7, tick: 638}
  task_5: {agent: agent_2, tick: 508}
  task_6: {agent: agent_9, tick: 97}
  task_7: {agent: agent_7, tick: 262}
  task_8: {agent: agent_8, tick: 153}
  task_9: {agent: agent_1, tick: 323}
  task_10: {agent: agent_7, tick: 575}
  task_11: {agent: agent_3, tick: 446}
  task_12: {agent: agent_0, tick: 143}
  task_13: {agent: agent_3, tick: 477}
  task_14: {agent: agent_5, tick: 443}
  task_15: {agent: agent_8, tick: 731}
  task_16: {agent: agent_8, tick: 421}
  task_17: {agent: agent_9, tick: 416}
  task_18: {agent: agent_4, tick: 287}
  task_19: {agent: agent_8, tick: 666}
  task_20: {agent: agent_0, tick: 478}
  task_21: {agent: agent_3, tick: 531}
  task_22: {agent: agent_4, tick: 345}
  task_23: {agent: agent_1, tick: 72}
  task_24: {agent: agent_7, tick: 394}
  task_25: {agent: agent_4, tick: 671}
  task_26: {agent: agent_6, tick: 307}
  task_27: {agent: agent_8, tick: 237}
  task_28: {agent: agent_6, tick: 72}
  task_29: {agent: agent_0, tick: 64}
  task_30: {agent: agent_3, tick: 561}
  task_31: {agent: agent_1, tick: 394}
  task_32: {agent: agent_3, tick: 604}
  task_33: {agent: agent_2, tick: 288}
  task_34: {agent: agent_3, tick: 101}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_4, tick: 226}
  task_37: {agent: agent_0, tick: 211}
  task_38: {agent: agent_2, tick: 717}
  task_39: {agent: agent_6, tick: 187}
  task_40: {agent: agent_6, tick: 709}
  task_41: {agent: agent_1, tick: 217}
  task_42: {agent: agent_5, tick: 165}
  task_43: {agent: agent_9, tick: 633}
  task_44: {agent: agent_3, tick: 710}
  task_45: {agent: agent_6, tick: 581}
  task_46: {agent: agent_9, tick: 256}
  task_47: {agent: agent_6, tick: 139}
  task_48: {agent: agent_4, tick: 499}
  task_49: {agent: agent_8, tick: 206}
  task_50: {agent: agent_8, tick: 272}
  task_51: {agent: agent_0, tick: 266}
  task_52: {agent: agent_0, tick: 247}
  task_53: {agent: agent_3, tick: 338}
  task_54: {agent: agent_1, tick: 158}
  task_55: {agent: agent_3, tick: 272}
  task_56: {agent: agent_4, tick: 467}
  task_57: {agent: agent_2, tick: 416}
  task_58: {agent: agent_8, tick: 491}
  task_59: {agent: agent_2, tick: 655}
  task_60: {agent: agent_0, tick: 385}
  task_61: {agent: agent_4, tick: 732}
  task_62: {agent: agent_7, tick: 91}
  task_63: {agent: agent_1, tick: 626}
  task_64: {agent: agent_4, tick: 588}
  task_65: {agent: agent_6, tick: 450}
  task_66: {agent: agent_9, tick: 360}
  task_67: {agent: agent_7, tick: 54}
  task_68: {agent: agent_9, tick: 476}
  task_69: {agent: agent_8, tick: 541}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 163}
  task_72: {agent: agent_0, tick: 310}
  task_73: {agent: agent_6, tick: 267}
  task_74: {agent: agent_3, tick: 394}
  task_75: {agent: agent_3, tick: 322}
  task_76: {agent: agent_8, tick: 355}
  task_77: {agent: agent_6, tick: 380}
  task_78: {agent: agent_2, tick: 372}
  task_79: {agent: agent_5, tick: 471}
  task_80: {agent: agent_5, tick: 332}
  task_81: {agent: agent_6, tick: 476}
  task_82: {agent: agent_2, tick: 142}
  task_83: {agent: agent_0, tick: 576}
  task_84: {agent: agent_5, tick: 92}
  task_85: {agent: agent_4, tick: 407}
  task_86: {agent: agent_5, tick: 389}
  task_87: {agent: agent_9, tick: 712}
  task_88: {agent: agent_5, tick: 651}
  task_89: {agent: agent_6, tick: 650}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_4, tick: 108}
  task_92: {agent: agent_8, tick: 74}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_2, tick: 556}
  task_95: {agent: agent_8, tick: 593}
  task_96: {agent: agent_7, tick: 735}
  task_97: {agent: agent_1, tick: 732}
  task_98: {agent: agent_5, tick: 725}
  task_99: {agent: agent_5, tick: 602}
wall_time_s: 0.473059475
