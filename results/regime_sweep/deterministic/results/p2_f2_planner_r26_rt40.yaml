mission: problem_2
approach: planner
seed: 122026
makespan_ticks: 979
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 181, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_4, tick: 557, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 625}
  task_1: {agent: agent_7, tick: 243}
  task_2: {agent: agent_3, tick: 135}
  task_3: {agent: agent_5, tick: 310}
  task_4: {agent: agent_7, tick: 455}
  task_5: {agent: agent_6, tick: 725}
  task_6: {agent: agent_9, tick: 97}
  task_7: {agent: agent_7, tick: 675}
  task_8: {agent: agent_8, tick: 153}
  task_9: {agent: agent_1, tick: 511}
  task_10: {agent: agent_0, tick: 720}
  task_11: {agent: agent_3, tick: 715}
  task_12: {agent: agent_0, tick: 143}
  task_13: {agent: agent_9, tick: 335}
  task_14: {agent: agent_5, tick: 344}
  task_15: {agent: agent_5, tick: 898}
  task_16: {agent: agent_5, tick: 387}
  task_17: {agent: agent_1, tick: 423}
  task_18: {agent: agent_0, tick: 537}
  task_19: {agent: agent_5, tick: 509}
  task_20: {agent: agent_0, tick: 379}
  task_21: {agent: agent_3, tick: 303}
  task_22: {agent: agent_6, tick: 667}
  task_23: {agent: agent_1, tick: 72}
  task_24: {agent: agent_1, tick: 334}
  task_25: {agent: agent_6, tick: 344}
  task_26: {agent: agent_0, tick: 290}
  task_27: {agent: agent_3, tick: 856}
  task_28: {agent: agent_6, tick: 72}
  task_29: {agent: agent_0, tick: 64}
  task_30: {agent: agent_3, tick: 245}
  task_31: {agent: agent_0, tick: 464}
  task_32: {agent: agent_3, tick: 871}
  task_33: {agent: agent_2, tick: 326}
  task_34: {agent: agent_3, tick: 101}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_3, tick: 360}
  task_37: {agent: agent_0, tick: 249}
  task_38: {agent: agent_5, tick: 428}
  task_39: {agent: agent_2, tick: 386}
  task_40: {agent: agent_6, tick: 910}
  task_41: {agent: agent_1, tick: 720}
  task_42: {agent: agent_5, tick: 165}
  task_43: {agent: agent_1, tick: 680}
  task_44: {agent: agent_3, tick: 455}
  task_45: {agent: agent_0, tick: 874}
  task_46: {agent: agent_9, tick: 375}
  task_47: {agent: agent_6, tick: 139}
  task_48: {agent: agent_6, tick: 453}
  task_49: {agent: agent_5, tick: 978}
  task_50: {agent: agent_3, tick: 835}
  task_51: {agent: agent_9, tick: 403}
  task_52: {agent: agent_9, tick: 430}
  task_53: {agent: agent_6, tick: 744}
  task_54: {agent: agent_1, tick: 158}
  task_55: {agent: agent_3, tick: 644}
  task_56: {agent: agent_3, tick: 762}
  task_57: {agent: agent_2, tick: 510}
  task_58: {agent: agent_3, tick: 975}
  task_59: {agent: agent_2, tick: 735}
  task_60: {agent: agent_6, tick: 522}
  task_61: {agent: agent_6, tick: 405}
  task_62: {agent: agent_7, tick: 91}
  task_63: {agent: agent_9, tick: 264}
  task_64: {agent: agent_2, tick: 634}
  task_65: {agent: agent_5, tick: 548}
  task_66: {agent: agent_7, tick: 505}
  task_67: {agent: agent_7, tick: 54}
  task_68: {agent: agent_7, tick: 284}
  task_69: {agent: agent_5, tick: 267}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 163}
  task_72: {agent: agent_9, tick: 639}
  task_73: {agent: agent_9, tick: 500}
  task_74: {agent: agent_4, tick: 267}
  task_75: {agent: agent_4, tick: 307}
  task_76: {agent: agent_4, tick: 390}
  task_77: {agent: agent_6, tick: 978}
  task_78: {agent: agent_2, tick: 466}
  task_79: {agent: agent_3, tick: 508}
  task_80: {agent: agent_4, tick: 549}
  task_81: {agent: agent_0, tick: 915}
  task_82: {agent: agent_2, tick: 142}
  task_83: {agent: agent_0, tick: 771}
  task_84: {agent: agent_5, tick: 92}
  task_85: {agent: agent_9, tick: 792}
  task_86: {agent: agent_5, tick: 708}
  task_87: {agent: agent_7, tick: 756}
  task_88: {agent: agent_4, tick: 482}
  task_89: {agent: agent_6, tick: 851}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_4, tick: 108}
  task_92: {agent: agent_8, tick: 74}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_2, tick: 812}
  task_95: {agent: agent_5, tick: 667}
  task_96: {agent: agent_7, tick: 386}
  task_97: {agent: agent_9, tick: 730}
  task_98: {agent: agent_5, tick: 842}
  task_99: {agent: agent_5, tick: 766}
wall_time_s: 0.383487048
