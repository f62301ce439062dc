mission: problem_2
approach: adaptive
seed: 122025
makespan_ticks: 730
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 173, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 475, repaired_by: agents, cause: injected, kind: partial, capability: gripper}
replans: {planner: 1, agents: 1}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 434}
  task_1: {agent: agent_7, tick: 449}
  task_2: {agent: agent_3, tick: 226}
  task_3: {agent: agent_4, tick: 426}
  task_4: {agent: agent_0, tick: 140}
  task_5: {agent: agent_2, tick: 438}
  task_6: {agent: agent_9, tick: 491}
  task_7: {agent: agent_7, tick: 35}
  task_8: {agent: agent_9, tick: 695}
  task_9: {agent: agent_7, tick: 567}
  task_10: {agent: agent_7, tick: 619}
  task_11: {agent: agent_3, tick: 330}
  task_12: {agent: agent_6, tick: 729}
  task_13: {agent: agent_9, tick: 130}
  task_14: {agent: agent_6, tick: 615}
  task_15: {agent: agent_5, tick: 469}
  task_16: {agent: agent_5, tick: 599}
  task_17: {agent: agent_1, tick: 77}
  task_18: {agent: agent_3, tick: 401}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_9, tick: 310}
  task_21: {agent: agent_5, tick: 292}
  task_22: {agent: agent_3, tick: 522}
  task_23: {agent: agent_5, tick: 137}
  task_24: {agent: agent_1, tick: 300}
  task_25: {agent: agent_4, tick: 694}
  task_26: {agent: agent_4, tick: 526}
  task_27: {agent: agent_5, tick: 489}
  task_28: {agent: agent_6, tick: 673}
  task_29: {agent: agent_0, tick: 293}
  task_30: {agent: agent_5, tick: 322}
  task_31: {agent: agent_1, tick: 170}
  task_32: {agent: agent_8, tick: 526}
  task_33: {agent: agent_2, tick: 280}
  task_34: {agent: agent_3, tick: 147}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_5, tick: 73}
  task_37: {agent: agent_6, tick: 253}
  task_38: {agent: agent_6, tick: 364}
  task_39: {agent: agent_6, tick: 78}
  task_40: {agent: agent_2, tick: 513}
  task_41: {agent: agent_0, tick: 238}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_0, tick: 602}
  task_44: {agent: agent_5, tick: 661}
  task_45: {agent: agent_6, tick: 446}
  task_46: {agent: agent_1, tick: 130}
  task_47: {agent: agent_0, tick: 386}
  task_48: {agent: agent_9, tick: 149}
  task_49: {agent: agent_5, tick: 406}
  task_50: {agent: agent_4, tick: 114}
  task_51: {agent: agent_9, tick: 353}
  task_52: {agent: agent_9, tick: 380}
  task_53: {agent: agent_3, tick: 103}
  task_54: {agent: agent_1, tick: 369}
  task_55: {agent: agent_3, tick: 695}
  task_56: {agent: agent_3, tick: 279}
  task_57: {agent: agent_4, tick: 479}
  task_58: {agent: agent_8, tick: 691}
  task_59: {agent: agent_4, tick: 598}
  task_60: {agent: agent_9, tick: 89}
  task_61: {agent: agent_9, tick: 640}
  task_62: {agent: agent_1, tick: 447}
  task_63: {agent: agent_7, tick: 282}
  task_64: {agent: agent_2, tick: 370}
  task_65: {agent: agent_2, tick: 135}
  task_66: {agent: agent_0, tick: 544}
  task_67: {agent: agent_7, tick: 86}
  task_68: {agent: agent_7, tick: 490}
  task_69: {agent: agent_5, tick: 544}
  task_70: {agent: agent_6, tick: 392}
  task_71: {agent: agent_0, tick: 112}
  task_72: {agent: agent_9, tick: 418}
  task_73: {agent: agent_0, tick: 469}
  task_74: {agent: agent_3, tick: 628}
  task_75: {agent: agent_3, tick: 86}
  task_76: {agent: agent_8, tick: 593}
  task_77: {agent: agent_6, tick: 320}
  task_78: {agent: agent_6, tick: 157}
  task_79: {agent: agent_8, tick: 630}
  task_80: {agent: agent_8, tick: 384}
  task_81: {agent: agent_8, tick: 131}
  task_82: {agent: agent_4, tick: 296}
  task_83: {agent: agent_0, tick: 56}
  task_84: {agent: agent_4, tick: 362}
  task_85: {agent: agent_3, tick: 464}
  task_86: {agent: agent_8, tick: 299}
  task_87: {agent: agent_0, tick: 681}
  task_88: {agent: agent_6, tick: 498}
  task_89: {agent: agent_6, tick: 574}
  task_90: {agent: agent_2, tick: 692}
  task_91: {agent: agent_4, tick: 69}
  task_92: {agent: agent_9, tick: 569}
  task_93: {agent: agent_2, tick: 587}
  task_94: {agent: agent_3, tick: 577}
  task_95: {agent: agent_8, tick: 103}
  task_96: {agent: agent_1, tick: 561}
  task_97: {agent: agent_7, tick: 388}
  task_98: {agent: agent_8, tick: 483}
  task_99: {agent: agent_8, tick: 266}
wall_time_s: 0.234563017
