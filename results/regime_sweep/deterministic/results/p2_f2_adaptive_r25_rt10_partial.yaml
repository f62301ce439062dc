mission: problem_2
approach: adaptive
seed: 122025
makespan_ticks: 700
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 173, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 445, repaired_by: agents, cause: injected, kind: partial, capability: gripper}
replans: {planner: 1, agents: 1}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 404}
  task_1: {agent: agent_7, tick: 419}
  task_2: {agent: agent_3, tick: 196}
  task_3: {agent: agent_4, tick: 396}
  task_4: {agent: agent_0, tick: 140}
  task_5: {agent: agent_2, tick: 408}
  task_6: {agent: agent_9, tick: 461}
  task_7: {agent: agent_7, tick: 35}
  task_8: {agent: agent_9, tick: 665}
  task_9: {agent: agent_7, tick: 537}
  task_10: {agent: agent_7, tick: 589}
  task_11: {agent: agent_3, tick: 300}
  task_12: {agent: agent_6, tick: 699}
  task_13: {agent: agent_9, tick: 130}
  task_14: {agent: agent_6, tick: 585}
  task_15: {agent: agent_5, tick: 439}
  task_16: {agent: agent_5, tick: 569}
  task_17: {agent: agent_1, tick: 77}
  task_18: {agent: agent_3, tick: 371}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_9, tick: 280}
  task_21: {agent: agent_5, tick: 262}
  task_22: {agent: agent_3, tick: 492}
  task_23: {agent: agent_5, tick: 137}
  task_24: {agent: agent_1, tick: 270}
  task_25: {agent: agent_4, tick: 664}
  task_26: {agent: agent_4, tick: 496}
  task_27: {agent: agent_5, tick: 459}
  task_28: {agent: agent_6, tick: 643}
  task_29: {agent: agent_0, tick: 263}
  task_30: {agent: agent_5, tick: 292}
  task_31: {agent: agent_1, tick: 170}
  task_32: {agent: agent_8, tick: 496}
  task_33: {agent: agent_2, tick: 250}
  task_34: {agent: agent_3, tick: 147}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_5, tick: 73}
  task_37: {agent: agent_6, tick: 223}
  task_38: {agent: agent_6, tick: 334}
  task_39: {agent: agent_6, tick: 78}
  task_40: {agent: agent_2, tick: 483}
  task_41: {agent: agent_0, tick: 208}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_0, tick: 572}
  task_44: {agent: agent_5, tick: 631}
  task_45: {agent: agent_6, tick: 416}
  task_46: {agent: agent_1, tick: 130}
  task_47: {agent: agent_0, tick: 356}
  task_48: {agent: agent_9, tick: 149}
  task_49: {agent: agent_5, tick: 376}
  task_50: {agent: agent_4, tick: 114}
  task_51: {agent: agent_9, tick: 323}
  task_52: {agent: agent_9, tick: 350}
  task_53: {agent: agent_3, tick: 103}
  task_54: {agent: agent_1, tick: 339}
  task_55: {agent: agent_3, tick: 665}
  task_56: {agent: agent_3, tick: 249}
  task_57: {agent: agent_4, tick: 449}
  task_58: {agent: agent_8, tick: 661}
  task_59: {agent: agent_4, tick: 568}
  task_60: {agent: agent_9, tick: 89}
  task_61: {agent: agent_9, tick: 610}
  task_62: {agent: agent_1, tick: 417}
  task_63: {agent: agent_7, tick: 252}
  task_64: {agent: agent_2, tick: 340}
  task_65: {agent: agent_2, tick: 135}
  task_66: {agent: agent_0, tick: 514}
  task_67: {agent: agent_7, tick: 86}
  task_68: {agent: agent_7, tick: 460}
  task_69: {agent: agent_5, tick: 514}
  task_70: {agent: agent_6, tick: 362}
  task_71: {agent: agent_0, tick: 112}
  task_72: {agent: agent_9, tick: 388}
  task_73: {agent: agent_0, tick: 439}
  task_74: {agent: agent_3, tick: 598}
  task_75: {agent: agent_3, tick: 86}
  task_76: {agent: agent_8, tick: 563}
  task_77: {agent: agent_6, tick: 290}
  task_78: {agent: agent_6, tick: 157}
  task_79: {agent: agent_8, tick: 600}
  task_80: {agent: agent_8, tick: 354}
  task_81: {agent: agent_8, tick: 131}
  task_82: {agent: agent_4, tick: 266}
  task_83: {agent: agent_0, tick: 56}
  task_84: {agent: agent_4, tick: 332}
  task_85: {agent: agent_3, tick: 434}
  task_86: {agent: agent_8, tick: 269}
  task_87: {agent: agent_0, tick: 651}
  task_88: {agent: agent_6, tick: 468}
  task_89: {agent: agent_6, tick: 544}
  task_90: {agent: agent_2, tick: 662}
  task_91: {agent: agent_4, tick: 69}
  task_92: {agent: agent_9, tick: 539}
  task_93: {agent: agent_2, tick: 557}
  task_94: {agent: agent_3, tick: 547}
  task_95: {agent: agent_8, tick: 103}
  task_96: {agent: agent_1, tick: 531}
  task_97: {agent: agent_7, tick: 358}
  task_98: {agent: agent_8, tick: 453}
  task_99: {agent: agent_8, tick: 236}
wall_time_s: 0.243293185
