mission: problem_2
approach: planner
seed: 122021
makespan_ticks: 745
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 160, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 452, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 89}
  task_1: {agent: agent_1, tick: 383}
  task_2: {agent: agent_3, tick: 429}
  task_3: {agent: agent_6, tick: 66}
  task_4: {agent: agent_9, tick: 501}
  task_5: {agent: agent_3, tick: 335}
  task_6: {agent: agent_7, tick: 81}
  task_7: {agent: agent_9, tick: 131}
  task_8: {agent: agent_0, tick: 134}
  task_9: {agent: agent_5, tick: 702}
  task_10: {agent: agent_1, tick: 730}
  task_11: {agent: agent_8, tick: 557}
  task_12: {agent: agent_0, tick: 580}
  task_13: {agent: agent_9, tick: 678}
  task_14: {agent: agent_2, tick: 253}
  task_15: {agent: agent_5, tick: 337}
  task_16: {agent: agent_4, tick: 248}
  task_17: {agent: agent_7, tick: 536}
  task_18: {agent: agent_3, tick: 402}
  task_19: {agent: agent_3, tick: 664}
  task_20: {agent: agent_9, tick: 88}
  task_21: {agent: agent_5, tick: 574}
  task_22: {agent: agent_8, tick: 444}
  task_23: {agent: agent_7, tick: 422}
  task_24: {agent: agent_1, tick: 72}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_3, tick: 157}
  task_27: {agent: agent_4, tick: 87}
  task_28: {agent: agent_6, tick: 523}
  task_29: {agent: agent_6, tick: 592}
  task_30: {agent: agent_5, tick: 515}
  task_31: {agent: agent_1, tick: 307}
  task_32: {agent: agent_4, tick: 72}
  task_33: {agent: agent_2, tick: 401}
  task_34: {agent: agent_4, tick: 744}
  task_35: {agent: agent_8, tick: 638}
  task_36: {agent: agent_8, tick: 507}
  task_37: {agent: agent_0, tick: 611}
  task_38: {agent: agent_4, tick: 606}
  task_39: {agent: agent_2, tick: 532}
  task_40: {agent: agent_3, tick: 51}
  task_41: {agent: agent_0, tick: 405}
  task_42: {agent: agent_5, tick: 300}
  task_43: {agent: agent_7, tick: 641}
  task_44: {agent: agent_4, tick: 413}
  task_45: {agent: agent_6, tick: 734}
  task_46: {agent: agent_1, tick: 351}
  task_47: {agent: agent_9, tick: 317}
  task_48: {agent: agent_9, tick: 697}
  task_49: {agent: agent_5, tick: 418}
  task_50: {agent: agent_5, tick: 452}
  task_51: {agent: agent_0, tick: 705}
  task_52: {agent: agent_6, tick: 100}
  task_53: {agent: agent_9, tick: 634}
  task_54: {agent: agent_7, tick: 688}
  task_55: {agent: agent_3, tick: 554}
  task_56: {agent: agent_5, tick: 618}
  task_57: {agent: agent_4, tick: 302}
  task_58: {agent: agent_3, tick: 106}
  task_59: {agent: agent_2, tick: 337}
  task_60: {agent: agent_6, tick: 296}
  task_61: {agent: agent_0, tick: 225}
  task_62: {agent: agent_7, tick: 270}
  task_63: {agent: agent_1, tick: 669}
  task_64: {agent: agent_6, tick: 237}
  task_65: {agent: agent_6, tick: 638}
  task_66: {agent: agent_7, tick: 582}
  task_67: {agent: agent_0, tick: 448}
  task_68: {agent: agent_1, tick: 580}
  task_69: {agent: agent_8, tick: 211}
  task_70: {agent: agent_6, tick: 679}
  task_71: {agent: agent_0, tick: 349}
  task_72: {agent: agent_1, tick: 510}
  task_73: {agent: agent_0, tick: 670}
  task_74: {agent: agent_8, tick: 617}
  task_75: {agent: agent_4, tick: 695}
  task_76: {agent: agent_8, tick: 271}
  task_77: {agent: agent_4, tick: 562}
  task_78: {agent: agent_4, tick: 378}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_8, tick: 78}
  task_81: {agent: agent_9, tick: 210}
  task_82: {agent: agent_5, tick: 235}
  task_83: {agent: agent_6, tick: 347}
  task_84: {agent: agent_2, tick: 662}
  task_85: {agent: agent_8, tick: 386}
  task_86: {agent: agent_8, tick: 737}
  task_87: {agent: agent_7, tick: 136}
  task_88: {agent: agent_2, tick: 743}
  task_89: {agent: agent_6, tick: 423}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 582}
  task_92: {agent: agent_0, tick: 285}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_3, tick: 273}
  task_95: {agent: agent_8, tick: 116}
  task_96: {agent: agent_9, tick: 370}
  task_97: {agent: agent_1, tick: 274}
  task_98: {agent: agent_5, tick: 138}
  task_99: {agent: agent_3, tick: 737}
wall_time_s: 0.413049189
