mission: problem_2
approach: planner
seed: 122002
makespan_ticks: 915
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 181, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_9, tick: 378, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 863}
  task_1: {agent: agent_1, tick: 161}
  task_2: {agent: agent_3, tick: 581}
  task_3: {agent: agent_5, tick: 131}
  task_4: {agent: agent_1, tick: 606}
  task_5: {agent: agent_2, tick: 658}
  task_6: {agent: agent_7, tick: 749}
  task_7: {agent: agent_7, tick: 134}
  task_8: {agent: agent_0, tick: 814}
  task_9: {agent: agent_1, tick: 764}
  task_10: {agent: agent_1, tick: 337}
  task_11: {agent: agent_8, tick: 700}
  task_12: {agent: agent_6, tick: 139}
  task_13: {agent: agent_8, tick: 535}
  task_14: {agent: agent_5, tick: 559}
  task_15: {agent: agent_8, tick: 913}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_0, tick: 300}
  task_18: {agent: agent_4, tick: 161}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_0, tick: 516}
  task_21: {agent: agent_8, tick: 590}
  task_22: {agent: agent_9, tick: 338}
  task_23: {agent: agent_7, tick: 586}
  task_24: {agent: agent_7, tick: 659}
  task_25: {agent: agent_2, tick: 336}
  task_26: {agent: agent_3, tick: 300}
  task_27: {agent: agent_5, tick: 365}
  task_28: {agent: agent_2, tick: 914}
  task_29: {agent: agent_4, tick: 904}
  task_30: {agent: agent_4, tick: 519}
  task_31: {agent: agent_8, tick: 659}
  task_32: {agent: agent_5, tick: 349}
  task_33: {agent: agent_2, tick: 852}
  task_34: {agent: agent_8, tick: 750}
  task_35: {agent: agent_4, tick: 264}
  task_36: {agent: agent_3, tick: 623}
  task_37: {agent: agent_0, tick: 567}
  task_38: {agent: agent_5, tick: 599}
  task_39: {agent: agent_6, tick: 89}
  task_40: {agent: agent_2, tick: 793}
  task_41: {agent: agent_0, tick: 99}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 305}
  task_44: {agent: agent_8, tick: 262}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_1, tick: 569}
  task_47: {agent: agent_3, tick: 180}
  task_48: {agent: agent_9, tick: 161}
  task_49: {agent: agent_4, tick: 604}
  task_50: {agent: agent_5, tick: 470}
  task_51: {agent: agent_0, tick: 163}
  task_52: {agent: agent_9, tick: 44}
  task_53: {agent: agent_9, tick: 271}
  task_54: {agent: agent_1, tick: 879}
  task_55: {agent: agent_5, tick: 60}
  task_56: {agent: agent_8, tick: 634}
  task_57: {agent: agent_4, tick: 322}
  task_58: {agent: agent_5, tick: 288}
  task_59: {agent: agent_2, tick: 759}
  task_60: {agent: agent_8, tick: 820}
  task_61: {agent: agent_0, tick: 866}
  task_62: {agent: agent_7, tick: 48}
  task_63: {agent: agent_1, tick: 110}
  task_64: {agent: agent_5, tick: 820}
  task_65: {agent: agent_3, tick: 825}
  task_66: {agent: agent_1, tick: 657}
  task_67: {agent: agent_7, tick: 81}
  task_68: {agent: agent_7, tick: 794}
  task_69: {agent: agent_8, tick: 106}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_0, tick: 734}
  task_72: {agent: agent_8, tick: 129}
  task_73: {agent: agent_0, tick: 625}
  task_74: {agent: agent_5, tick: 913}
  task_75: {agent: agent_3, tick: 670}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_3, tick: 113}
  task_78: {agent: agent_3, tick: 370}
  task_79: {agent: agent_5, tick: 93}
  task_80: {agent: agent_4, tick: 788}
  task_81: {agent: agent_0, tick: 361}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_8, tick: 870}
  task_84: {agent: agent_2, tick: 290}
  task_85: {agent: agent_3, tick: 555}
  task_86: {agent: agent_8, tick: 344}
  task_87: {agent: agent_7, tick: 479}
  task_88: {agent: agent_4, tick: 831}
  task_89: {agent: agent_3, tick: 774}
  task_90: {agent: agent_2, tick: 496}
  task_91: {agent: agent_9, tick: 141}
  task_92: {agent: agent_4, tick: 671}
  task_93: {agent: agent_2, tick: 563}
  task_94: {agent: agent_5, tick: 862}
  task_95: {agent: agent_5, tick: 700}
  task_96: {agent: agent_7, tick: 896}
  task_97: {agent: agent_1, tick: 516}
  task_98: {agent: agent_3, tick: 912}
  task_99: {agent: agent_5, tick: 673}
wall_time_s: 0.321231598
