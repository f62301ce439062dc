mission: problem_2
approach: planner
seed: 122002
makespan_ticks: 924
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 181, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_9, tick: 676, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 575}
  task_1: {agent: agent_1, tick: 161}
  task_2: {agent: agent_4, tick: 386}
  task_3: {agent: agent_5, tick: 131}
  task_4: {agent: agent_9, tick: 360}
  task_5: {agent: agent_4, tick: 485}
  task_6: {agent: agent_7, tick: 586}
  task_7: {agent: agent_7, tick: 134}
  task_8: {agent: agent_3, tick: 911}
  task_9: {agent: agent_1, tick: 360}
  task_10: {agent: agent_7, tick: 416}
  task_11: {agent: agent_8, tick: 522}
  task_12: {agent: agent_6, tick: 139}
  task_13: {agent: agent_4, tick: 660}
  task_14: {agent: agent_6, tick: 440}
  task_15: {agent: agent_8, tick: 838}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_5, tick: 509}
  task_18: {agent: agent_4, tick: 161}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_0, tick: 854}
  task_21: {agent: agent_8, tick: 624}
  task_22: {agent: agent_9, tick: 517}
  task_23: {agent: agent_1, tick: 490}
  task_24: {agent: agent_1, tick: 880}
  task_25: {agent: agent_6, tick: 840}
  task_26: {agent: agent_0, tick: 923}
  task_27: {agent: agent_4, tick: 840}
  task_28: {agent: agent_2, tick: 370}
  task_29: {agent: agent_8, tick: 921}
  task_30: {agent: agent_2, tick: 552}
  task_31: {agent: agent_1, tick: 530}
  task_32: {agent: agent_5, tick: 538}
  task_33: {agent: agent_2, tick: 441}
  task_34: {agent: agent_4, tick: 528}
  task_35: {agent: agent_3, tick: 466}
  task_36: {agent: agent_4, tick: 428}
  task_37: {agent: agent_3, tick: 368}
  task_38: {agent: agent_6, tick: 480}
  task_39: {agent: agent_6, tick: 89}
  task_40: {agent: agent_6, tick: 531}
  task_41: {agent: agent_0, tick: 99}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_1, tick: 657}
  task_44: {agent: agent_3, tick: 327}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_0, tick: 310}
  task_47: {agent: agent_3, tick: 180}
  task_48: {agent: agent_9, tick: 161}
  task_49: {agent: agent_3, tick: 856}
  task_50: {agent: agent_4, tick: 818}
  task_51: {agent: agent_0, tick: 163}
  task_52: {agent: agent_9, tick: 44}
  task_53: {agent: agent_0, tick: 391}
  task_54: {agent: agent_9, tick: 819}
  task_55: {agent: agent_5, tick: 60}
  task_56: {agent: agent_8, tick: 569}
  task_57: {agent: agent_6, tick: 322}
  task_58: {agent: agent_5, tick: 438}
  task_59: {agent: agent_6, tick: 386}
  task_60: {agent: agent_9, tick: 426}
  task_61: {agent: agent_4, tick: 907}
  task_62: {agent: agent_7, tick: 48}
  task_63: {agent: agent_1, tick: 110}
  task_64: {agent: agent_6, tick: 614}
  task_65: {agent: agent_2, tick: 854}
  task_66: {agent: agent_7, tick: 866}
  task_67: {agent: agent_7, tick: 81}
  task_68: {agent: agent_9, tick: 329}
  task_69: {agent: agent_8, tick: 106}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_0, tick: 583}
  task_72: {agent: agent_8, tick: 129}
  task_73: {agent: agent_9, tick: 623}
  task_74: {agent: agent_4, tick: 623}
  task_75: {agent: agent_3, tick: 443}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_3, tick: 113}
  task_78: {agent: agent_5, tick: 364}
  task_79: {agent: agent_5, tick: 93}
  task_80: {agent: agent_5, tick: 911}
  task_81: {agent: agent_0, tick: 659}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_0, tick: 527}
  task_84: {agent: agent_2, tick: 652}
  task_85: {agent: agent_4, tick: 360}
  task_86: {agent: agent_8, tick: 362}
  task_87: {agent: agent_7, tick: 525}
  task_88: {agent: agent_2, tick: 904}
  task_89: {agent: agent_5, tick: 619}
  task_90: {agent: agent_6, tick: 910}
  task_91: {agent: agent_9, tick: 141}
  task_92: {agent: agent_0, tick: 504}
  task_93: {agent: agent_2, tick: 522}
  task_94: {agent: agent_4, tick: 572}
  task_95: {agent: agent_8, tick: 393}
  task_96: {agent: agent_9, tick: 874}
  task_97: {agent: agent_0, tick: 364}
  task_98: {agent: agent_3, tick: 624}
  task_99: {agent: agent_5, tick: 829}
wall_time_s: 0.443625402
