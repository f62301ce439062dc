mission: problem_2
approach: planner
seed: 122002
makespan_ticks: 844
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 181, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_9, tick: 636, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 535}
  task_1: {agent: agent_1, tick: 161}
  task_2: {agent: agent_4, tick: 346}
  task_3: {agent: agent_5, tick: 131}
  task_4: {agent: agent_9, tick: 320}
  task_5: {agent: agent_4, tick: 445}
  task_6: {agent: agent_7, tick: 546}
  task_7: {agent: agent_7, tick: 134}
  task_8: {agent: agent_3, tick: 831}
  task_9: {agent: agent_1, tick: 320}
  task_10: {agent: agent_7, tick: 376}
  task_11: {agent: agent_8, tick: 482}
  task_12: {agent: agent_6, tick: 139}
  task_13: {agent: agent_4, tick: 620}
  task_14: {agent: agent_6, tick: 400}
  task_15: {agent: agent_8, tick: 758}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_5, tick: 469}
  task_18: {agent: agent_4, tick: 161}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_0, tick: 774}
  task_21: {agent: agent_8, tick: 584}
  task_22: {agent: agent_9, tick: 477}
  task_23: {agent: agent_1, tick: 450}
  task_24: {agent: agent_1, tick: 800}
  task_25: {agent: agent_6, tick: 760}
  task_26: {agent: agent_0, tick: 843}
  task_27: {agent: agent_4, tick: 760}
  task_28: {agent: agent_2, tick: 330}
  task_29: {agent: agent_8, tick: 841}
  task_30: {agent: agent_2, tick: 512}
  task_31: {agent: agent_1, tick: 490}
  task_32: {agent: agent_5, tick: 498}
  task_33: {agent: agent_2, tick: 401}
  task_34: {agent: agent_4, tick: 488}
  task_35: {agent: agent_3, tick: 426}
  task_36: {agent: agent_4, tick: 388}
  task_37: {agent: agent_3, tick: 328}
  task_38: {agent: agent_6, tick: 440}
  task_39: {agent: agent_6, tick: 89}
  task_40: {agent: agent_6, tick: 491}
  task_41: {agent: agent_0, tick: 99}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_1, tick: 617}
  task_44: {agent: agent_3, tick: 287}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_0, tick: 270}
  task_47: {agent: agent_3, tick: 180}
  task_48: {agent: agent_9, tick: 161}
  task_49: {agent: agent_3, tick: 776}
  task_50: {agent: agent_4, tick: 738}
  task_51: {agent: agent_0, tick: 163}
  task_52: {agent: agent_9, tick: 44}
  task_53: {agent: agent_0, tick: 351}
  task_54: {agent: agent_9, tick: 739}
  task_55: {agent: agent_5, tick: 60}
  task_56: {agent: agent_8, tick: 529}
  task_57: {agent: agent_6, tick: 282}
  task_58: {agent: agent_5, tick: 398}
  task_59: {agent: agent_6, tick: 346}
  task_60: {agent: agent_9, tick: 386}
  task_61: {agent: agent_4, tick: 827}
  task_62: {agent: agent_7, tick: 48}
  task_63: {agent: agent_1, tick: 110}
  task_64: {agent: agent_6, tick: 574}
  task_65: {agent: agent_2, tick: 774}
  task_66: {agent: agent_7, tick: 786}
  task_67: {agent: agent_7, tick: 81}
  task_68: {agent: agent_9, tick: 289}
  task_69: {agent: agent_8, tick: 106}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_0, tick: 543}
  task_72: {agent: agent_8, tick: 129}
  task_73: {agent: agent_9, tick: 583}
  task_74: {agent: agent_4, tick: 583}
  task_75: {agent: agent_3, tick: 403}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_3, tick: 113}
  task_78: {agent: agent_5, tick: 324}
  task_79: {agent: agent_5, tick: 93}
  task_80: {agent: agent_5, tick: 831}
  task_81: {agent: agent_0, tick: 619}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_0, tick: 487}
  task_84: {agent: agent_2, tick: 612}
  task_85: {agent: agent_4, tick: 320}
  task_86: {agent: agent_8, tick: 322}
  task_87: {agent: agent_7, tick: 485}
  task_88: {agent: agent_2, tick: 824}
  task_89: {agent: agent_5, tick: 579}
  task_90: {agent: agent_6, tick: 830}
  task_91: {agent: agent_9, tick: 141}
  task_92: {agent: agent_0, tick: 464}
  task_93: {agent: agent_2, tick: 482}
  task_94: {agent: agent_4, tick: 532}
  task_95: {agent: agent_8, tick: 353}
  task_96: {agent: agent_9, tick: 794}
  task_97: {agent: agent_0, tick: 324}
  task_98: {agent: agent_3, tick: 584}
  task_99: {agent: agent_5, tick: 749}
wall_time_s: 0.378288515
