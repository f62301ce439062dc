mission: problem_2
approach: planner
seed: 123002
makespan_ticks: 758
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 176, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_3, tick: 285, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_8, tick: 620, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 713}
  task_1: {agent: agent_1, tick: 448}
  task_2: {agent: agent_2, tick: 757}
  task_3: {agent: agent_6, tick: 336}
  task_4: {agent: agent_7, tick: 451}
  task_5: {agent: agent_2, tick: 544}
  task_6: {agent: agent_7, tick: 276}
  task_7: {agent: agent_1, tick: 526}
  task_8: {agent: agent_0, tick: 234}
  task_9: {agent: agent_9, tick: 498}
  task_10: {agent: agent_7, tick: 544}
  task_11: {agent: agent_4, tick: 353}
  task_12: {agent: agent_8, tick: 730}
  task_13: {agent: agent_4, tick: 268}
  task_14: {agent: agent_2, tick: 213}
  task_15: {agent: agent_4, tick: 119}
  task_16: {agent: agent_8, tick: 484}
  task_17: {agent: agent_1, tick: 166}
  task_18: {agent: agent_4, tick: 479}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_8, tick: 438}
  task_21: {agent: agent_3, tick: 375}
  task_22: {agent: agent_0, tick: 598}
  task_23: {agent: agent_1, tick: 387}
  task_24: {agent: agent_7, tick: 392}
  task_25: {agent: agent_6, tick: 95}
  task_26: {agent: agent_3, tick: 148}
  task_27: {agent: agent_4, tick: 139}
  task_28: {agent: agent_5, tick: 448}
  task_29: {agent: agent_8, tick: 369}
  task_30: {agent: agent_4, tick: 237}
  task_31: {agent: agent_1, tick: 275}
  task_32: {agent: agent_3, tick: 510}
  task_33: {agent: agent_6, tick: 752}
  task_34: {agent: agent_4, tick: 678}
  task_35: {agent: agent_5, tick: 606}
  task_36: {agent: agent_4, tick: 579}
  task_37: {agent: agent_3, tick: 108}
  task_38: {agent: agent_5, tick: 396}
  task_39: {agent: agent_2, tick: 359}
  task_40: {agent: agent_3, tick: 37}
  task_41: {agent: agent_9, tick: 616}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_9, tick: 249}
  task_44: {agent: agent_5, tick: 752}
  task_45: {agent: agent_9, tick: 148}
  task_46: {agent: agent_1, tick: 235}
  task_47: {agent: agent_9, tick: 69}
  task_48: {agent: agent_4, tick: 213}
  task_49: {agent: agent_3, tick: 473}
  task_50: {agent: agent_4, tick: 174}
  task_51: {agent: agent_8, tick: 557}
  task_52: {agent: agent_8, tick: 584}
  task_53: {agent: agent_4, tick: 602}
  task_54: {agent: agent_7, tick: 53}
  task_55: {agent: agent_5, tick: 575}
  task_56: {agent: agent_4, tick: 400}
  task_57: {agent: agent_3, tick: 75}
  task_58: {agent: agent_5, tick: 143}
  task_59: {agent: agent_5, tick: 92}
  task_60: {agent: agent_0, tick: 507}
  task_61: {agent: agent_0, tick: 126}
  task_62: {agent: agent_1, tick: 565}
  task_63: {agent: agent_9, tick: 435}
  task_64: {agent: agent_5, tick: 268}
  task_65: {agent: agent_6, tick: 478}
  task_66: {agent: agent_9, tick: 341}
  task_67: {agent: agent_9, tick: 576}
  task_68: {agent: agent_1, tick: 54}
  task_69: {agent: agent_8, tick: 517}
  task_70: {agent: agent_5, tick: 471}
  task_71: {agent: agent_0, tick: 432}
  task_72: {agent: agent_7, tick: 719}
  task_73: {agent: agent_8, tick: 680}
  task_74: {agent: agent_4, tick: 737}
  task_75: {agent: agent_5, tick: 671}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_2, tick: 278}
  task_78: {agent: agent_2, tick: 439}
  task_79: {agent: agent_5, tick: 20}
  task_80: {agent: agent_8, tick: 274}
  task_81: {agent: agent_6, tick: 440}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_6, tick: 577}
  task_84: {agent: agent_6, tick: 562}
  task_85: {agent: agent_4, tick: 542}
  task_86: {agent: agent_8, tick: 173}
  task_87: {agent: agent_1, tick: 121}
  task_88: {agent: agent_6, tick: 416}
  task_89: {agent: agent_6, tick: 278}
  task_90: {agent: agent_6, tick: 165}
  task_91: {agent: agent_0, tick: 373}
  task_92: {agent: agent_0, tick: 746}
  task_93: {agent: agent_2, tick: 695}
  task_94: {agent: agent_2, tick: 592}
  task_95: {agent: agent_3, tick: 582}
  task_96: {agent: agent_7, tick: 109}
  task_97: {agent: agent_1, tick: 323}
  task_98: {agent: agent_3, tick: 679}
  task_99: {agent: agent_8, tick: 140}
wall_time_s: 0.383908192
