mission: problem_2
approach: adaptive
seed: 122027
makespan_ticks: 841
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 157, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 312, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 1, agents: 1}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 573}
  task_1: {agent: agent_0, tick: 519}
  task_2: {agent: agent_5, tick: 840}
  task_3: {agent: agent_2, tick: 825}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_5, tick: 776}
  task_6: {agent: agent_0, tick: 643}
  task_7: {agent: agent_1, tick: 564}
  task_8: {agent: agent_9, tick: 294}
  task_9: {agent: agent_7, tick: 705}
  task_10: {agent: agent_1, tick: 464}
  task_11: {agent: agent_4, tick: 638}
  task_12: {agent: agent_8, tick: 678}
  task_13: {agent: agent_0, tick: 448}
  task_14: {agent: agent_4, tick: 308}
  task_15: {agent: agent_5, tick: 407}
  task_16: {agent: agent_4, tick: 351}
  task_17: {agent: agent_0, tick: 385}
  task_18: {agent: agent_4, tick: 587}
  task_19: {agent: agent_8, tick: 330}
  task_20: {agent: agent_8, tick: 117}
  task_21: {agent: agent_4, tick: 740}
  task_22: {agent: agent_9, tick: 776}
  task_23: {agent: agent_7, tick: 513}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_5, tick: 441}
  task_26: {agent: agent_4, tick: 87}
  task_27: {agent: agent_8, tick: 221}
  task_28: {agent: agent_2, tick: 774}
  task_29: {agent: agent_6, tick: 70}
  task_30: {agent: agent_4, tick: 770}
  task_31: {agent: agent_1, tick: 115}
  task_32: {agent: agent_8, tick: 236}
  task_33: {agent: agent_2, tick: 663}
  task_34: {agent: agent_5, tick: 721}
  task_35: {agent: agent_3, tick: 148}
  task_36: {agent: agent_5, tick: 810}
  task_37: {agent: agent_9, tick: 528}
  task_38: {agent: agent_6, tick: 241}
  task_39: {agent: agent_2, tick: 581}
  task_40: {agent: agent_2, tick: 383}
  task_41: {agent: agent_1, tick: 357}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_7, tick: 313}
  task_44: {agent: agent_8, tick: 715}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_0, tick: 488}
  task_47: {agent: agent_0, tick: 138}
  task_48: {agent: agent_4, tick: 783}
  task_49: {agent: agent_5, tick: 509}
  task_50: {agent: agent_5, tick: 544}
  task_51: {agent: agent_4, tick: 189}
  task_52: {agent: agent_9, tick: 488}
  task_53: {agent: agent_9, tick: 709}
  task_54: {agent: agent_7, tick: 248}
  task_55: {agent: agent_4, tick: 443}
  task_56: {agent: agent_4, tick: 685}
  task_57: {agent: agent_4, tick: 124}
  task_58: {agent: agent_3, tick: 62}
  task_59: {agent: agent_2, tick: 448}
  task_60: {agent: agent_9, tick: 448}
  task_61: {agent: agent_9, tick: 346}
  task_62: {agent: agent_1, tick: 603}
  task_63: {agent: agent_7, tick: 641}
  task_64: {agent: agent_5, tick: 633}
  task_65: {agent: agent_6, tick: 117}
  task_66: {agent: agent_1, tick: 332}
  task_67: {agent: agent_0, tick: 248}
  task_68: {agent: agent_7, tick: 421}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_6, tick: 269}
  task_71: {agent: agent_0, tick: 709}
  task_72: {agent: agent_7, tick: 351}
  task_73: {agent: agent_9, tick: 654}
  task_74: {agent: agent_4, tick: 509}
  task_75: {agent: agent_3, tick: 124}
  task_76: {agent: agent_4, tick: 255}
  task_77: {agent: agent_2, tick: 725}
  task_78: {agent: agent_2, tick: 529}
  task_79: {agent: agent_4, tick: 376}
  task_80: {agent: agent_8, tick: 417}
  task_81: {agent: agent_8, tick: 437}
  task_82: {agent: agent_5, tick: 294}
  task_83: {agent: agent_0, tick: 328}
  task_84: {agent: agent_5, tick: 359}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_8, tick: 492}
  task_87: {agent: agent_1, tick: 691}
  task_88: {agent: agent_5, tick: 148}
  task_89: {agent: agent_2, tick: 325}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_0, tick: 580}
  task_92: {agent: agent_0, tick: 305}
  task_93: {agent: agent_2, tick: 228}
  task_94: {agent: agent_5, tick: 675}
  task_95: {agent: agent_8, tick: 523}
  task_96: {agent: agent_9, tick: 582}
  task_97: {agent: agent_1, tick: 224}
  task_98: {agent: agent_5, tick: 237}
  task_99: {agent: agent_5, tick: 99}
wall_time_s: 0.252313202
