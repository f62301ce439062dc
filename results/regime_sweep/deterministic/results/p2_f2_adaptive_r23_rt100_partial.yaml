mission: problem_2
approach: adaptive
seed: 122023
makespan_ticks: 713
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 464, repaired_by: agents, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_5, tick: 514, repaired_by: agents, cause: injected, kind: partial, capability: gripper}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 129}
  task_1: {agent: agent_0, tick: 477}
  task_2: {agent: agent_3, tick: 712}
  task_3: {agent: agent_5, tick: 267}
  task_4: {agent: agent_7, tick: 429}
  task_5: {agent: agent_6, tick: 316}
  task_6: {agent: agent_7, tick: 208}
  task_7: {agent: agent_1, tick: 212}
  task_8: {agent: agent_0, tick: 418}
  task_9: {agent: agent_8, tick: 232}
  task_10: {agent: agent_7, tick: 595}
  task_11: {agent: agent_5, tick: 608}
  task_12: {agent: agent_9, tick: 111}
  task_13: {agent: agent_8, tick: 290}
  task_14: {agent: agent_5, tick: 508}
  task_15: {agent: agent_4, tick: 501}
  task_16: {agent: agent_3, tick: 390}
  task_17: {agent: agent_1, tick: 597}
  task_18: {agent: agent_8, tick: 377}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_6, tick: 524}
  task_21: {agent: agent_4, tick: 189}
  task_22: {agent: agent_9, tick: 541}
  task_23: {agent: agent_1, tick: 417}
  task_24: {agent: agent_1, tick: 344}
  task_25: {agent: agent_4, tick: 460}
  task_26: {agent: agent_9, tick: 39}
  task_27: {agent: agent_3, tick: 58}
  task_28: {agent: agent_6, tick: 61}
  task_29: {agent: agent_9, tick: 407}
  task_30: {agent: agent_4, tick: 219}
  task_31: {agent: agent_1, tick: 457}
  task_32: {agent: agent_8, tick: 110}
  task_33: {agent: agent_6, tick: 183}
  task_34: {agent: agent_8, tick: 450}
  task_35: {agent: agent_5, tick: 197}
  task_36: {agent: agent_8, tick: 407}
  task_37: {agent: agent_9, tick: 66}
  task_38: {agent: agent_2, tick: 327}
  task_39: {agent: agent_2, tick: 399}
  task_40: {agent: agent_3, tick: 534}
  task_41: {agent: agent_0, tick: 265}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_1, tick: 137}
  task_44: {agent: agent_8, tick: 594}
  task_45: {agent: agent_9, tick: 338}
  task_46: {agent: agent_1, tick: 33}
  task_47: {agent: agent_9, tick: 224}
  task_48: {agent: agent_4, tick: 232}
  task_49: {agent: agent_8, tick: 189}
  task_50: {agent: agent_4, tick: 361}
  task_51: {agent: agent_0, tick: 517}
  task_52: {agent: agent_3, tick: 427}
  task_53: {agent: agent_3, tick: 618}
  task_54: {agent: agent_9, tick: 260}
  task_55: {agent: agent_3, tick: 487}
  task_56: {agent: agent_4, tick: 134}
  task_57: {agent: agent_6, tick: 224}
  task_58: {agent: agent_8, tick: 541}
  task_59: {agent: agent_5, tick: 92}
  task_60: {agent: agent_6, tick: 426}
  task_61: {agent: agent_4, tick: 424}
  task_62: {agent: agent_7, tick: 490}
  task_63: {agent: agent_7, tick: 387}
  task_64: {agent: agent_3, tick: 670}
  task_65: {agent: agent_5, tick: 417}
  task_66: {agent: agent_1, tick: 181}
  task_67: {agent: agent_7, tick: 54}
  task_68: {agent: agent_7, tick: 148}
  task_69: {agent: agent_5, tick: 468}
  task_70: {agent: agent_2, tick: 544}
  task_71: {agent: agent_4, tick: 323}
  task_72: {agent: agent_7, tick: 290}
  task_73: {agent: agent_0, tick: 593}
  task_74: {agent: agent_5, tick: 176}
  task_75: {agent: agent_3, tick: 602}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_6, tick: 119}
  task_78: {agent: agent_2, tick: 479}
  task_79: {agent: agent_5, tick: 20}
  task_80: {agent: agent_3, tick: 267}
  task_81: {agent: agent_0, tick: 230}
  task_82: {agent: agent_2, tick: 203}
  task_83: {agent: agent_0, tick: 56}
  task_84: {agent: agent_4, tick: 570}
  task_85: {agent: agent_9, tick: 602}
  task_86: {agent: agent_3, tick: 323}
  task_87: {agent: agent_7, tick: 263}
  task_88: {agent: agent_2, tick: 601}
  task_89: {agent: agent_2, tick: 282}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_0, tick: 143}
  task_92: {agent: agent_0, tick: 339}
  task_93: {agent: agent_4, tick: 258}
  task_94: {agent: agent_6, tick: 364}
  task_95: {agent: agent_5, tick: 380}
  task_96: {agent: agent_9, tick: 157}
  task_97: {agent: agent_1, tick: 496}
  task_98: {agent: agent_3, tick: 179}
  task_99: {agent: agent_5, tick: 352}
wall_time_s: 0.125879956
