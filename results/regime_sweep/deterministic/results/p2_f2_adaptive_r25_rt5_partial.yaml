mission: problem_2
approach: adaptive
seed: 122025
makespan_ticks: 695
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 173, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 440, repaired_by: agents, cause: injected, kind: partial, capability: gripper}
replans: {planner: 1, agents: 1}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 399}
  task_1: {agent: agent_7, tick: 414}
  task_2: {agent: agent_3, tick: 191}
  task_3: {agent: agent_4, tick: 391}
  task_4: {agent: agent_0, tick: 140}
  task_5: {agent: agent_2, tick: 403}
  task_6: {agent: agent_9, tick: 456}
  task_7: {agent: agent_7, tick: 35}
  task_8: {agent: agent_9, tick: 660}
  task_9: {agent: agent_7, tick: 532}
  task_10: {agent: agent_7, tick: 584}
  task_11: {agent: agent_3, tick: 295}
  task_12: {agent: agent_6, tick: 694}
  task_13: {agent: agent_9, tick: 130}
  task_14: {agent: agent_6, tick: 580}
  task_15: {agent: agent_5, tick: 434}
  task_16: {agent: agent_5, tick: 564}
  task_17: {agent: agent_1, tick: 77}
  task_18: {agent: agent_3, tick: 366}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_9, tick: 275}
  task_21: {agent: agent_5, tick: 257}
  task_22: {agent: agent_3, tick: 487}
  task_23: {agent: agent_5, tick: 137}
  task_24: {agent: agent_1, tick: 265}
  task_25: {agent: agent_4, tick: 659}
  task_26: {agent: agent_4, tick: 491}
  task_27: {agent: agent_5, tick: 454}
  task_28: {agent: agent_6, tick: 638}
  task_29: {agent: agent_0, tick: 258}
  task_30: {agent: agent_5, tick: 287}
  task_31: {agent: agent_1, tick: 170}
  task_32: {agent: agent_8, tick: 491}
  task_33: {agent: agent_2, tick: 245}
  task_34: {agent: agent_3, tick: 147}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_5, tick: 73}
  task_37: {agent: agent_6, tick: 218}
  task_38: {agent: agent_6, tick: 329}
  task_39: {agent: agent_6, tick: 78}
  task_40: {agent: agent_2, tick: 478}
  task_41: {agent: agent_0, tick: 203}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_0, tick: 567}
  task_44: {agent: agent_5, tick: 626}
  task_45: {agent: agent_6, tick: 411}
  task_46: {agent: agent_1, tick: 130}
  task_47: {agent: agent_0, tick: 351}
  task_48: {agent: agent_9, tick: 149}
  task_49: {agent: agent_5, tick: 371}
  task_50: {agent: agent_4, tick: 114}
  task_51: {agent: agent_9, tick: 318}
  task_52: {agent: agent_9, tick: 345}
  task_53: {agent: agent_3, tick: 103}
  task_54: {agent: agent_1, tick: 334}
  task_55: {agent: agent_3, tick: 660}
  task_56: {agent: agent_3, tick: 244}
  task_57: {agent: agent_4, tick: 444}
  task_58: {agent: agent_8, tick: 656}
  task_59: {agent: agent_4, tick: 563}
  task_60: {agent: agent_9, tick: 89}
  task_61: {agent: agent_9, tick: 605}
  task_62: {agent: agent_1, tick: 412}
  task_63: {agent: agent_7, tick: 247}
  task_64: {agent: agent_2, tick: 335}
  task_65: {agent: agent_2, tick: 135}
  task_66: {agent: agent_0, tick: 509}
  task_67: {agent: agent_7, tick: 86}
  task_68: {agent: agent_7, tick: 455}
  task_69: {agent: agent_5, tick: 509}
  task_70: {agent: agent_6, tick: 357}
  task_71: {agent: agent_0, tick: 112}
  task_72: {agent: agent_9, tick: 383}
  task_73: {agent: agent_0, tick: 434}
  task_74: {agent: agent_3, tick: 593}
  task_75: {agent: agent_3, tick: 86}
  task_76: {agent: agent_8, tick: 558}
  task_77: {agent: agent_6, tick: 285}
  task_78: {agent: agent_6, tick: 157}
  task_79: {agent: agent_8, tick: 595}
  task_80: {agent: agent_8, tick: 349}
  task_81: {agent: agent_8, tick: 131}
  task_82: {agent: agent_4, tick: 261}
  task_83: {agent: agent_0, tick: 56}
  task_84: {agent: agent_4, tick: 327}
  task_85: {agent: agent_3, tick: 429}
  task_86: {agent: agent_8, tick: 264}
  task_87: {agent: agent_0, tick: 646}
  task_88: {agent: agent_6, tick: 463}
  task_89: {agent: agent_6, tick: 539}
  task_90: {agent: agent_2, tick: 657}
  task_91: {agent: agent_4, tick: 69}
  task_92: {agent: agent_9, tick: 534}
  task_93: {agent: agent_2, tick: 552}
  task_94: {agent: agent_3, tick: 542}
  task_95: {agent: agent_8, tick: 103}
  task_96: {agent: agent_1, tick: 526}
  task_97: {agent: agent_7, tick: 353}
  task_98: {agent: agent_8, tick: 448}
  task_99: {agent: agent_8, tick: 231}
wall_time_s: 0.235457001
