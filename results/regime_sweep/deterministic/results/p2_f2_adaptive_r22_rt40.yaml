mission: problem_2
approach: adaptive
seed: 122022
makespan_ticks: 793
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 186, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_0, tick: 534, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 522}
  task_1: {agent: agent_0, tick: 168}
  task_2: {agent: agent_3, tick: 579}
  task_3: {agent: agent_5, tick: 44}
  task_4: {agent: agent_7, tick: 163}
  task_5: {agent: agent_3, tick: 516}
  task_6: {agent: agent_7, tick: 479}
  task_7: {agent: agent_1, tick: 142}
  task_8: {agent: agent_0, tick: 262}
  task_9: {agent: agent_7, tick: 104}
  task_10: {agent: agent_7, tick: 373}
  task_11: {agent: agent_3, tick: 152}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_9, tick: 497}
  task_14: {agent: agent_2, tick: 188}
  task_15: {agent: agent_5, tick: 258}
  task_16: {agent: agent_4, tick: 178}
  task_17: {agent: agent_1, tick: 478}
  task_18: {agent: agent_9, tick: 436}
  task_19: {agent: agent_5, tick: 599}
  task_20: {agent: agent_6, tick: 124}
  task_21: {agent: agent_3, tick: 687}
  task_22: {agent: agent_9, tick: 350}
  task_23: {agent: agent_9, tick: 221}
  task_24: {agent: agent_1, tick: 314}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_4, tick: 603}
  task_27: {agent: agent_5, tick: 395}
  task_28: {agent: agent_4, tick: 236}
  task_29: {agent: agent_6, tick: 306}
  task_30: {agent: agent_6, tick: 468}
  task_31: {agent: agent_9, tick: 467}
  task_32: {agent: agent_5, tick: 409}
  task_33: {agent: agent_2, tick: 494}
  task_34: {agent: agent_8, tick: 128}
  task_35: {agent: agent_4, tick: 47}
  task_36: {agent: agent_3, tick: 550}
  task_37: {agent: agent_3, tick: 292}
  task_38: {agent: agent_6, tick: 66}
  task_39: {agent: agent_4, tick: 523}
  task_40: {agent: agent_2, tick: 434}
  task_41: {agent: agent_0, tick: 66}
  task_42: {agent: agent_2, tick: 345}
  task_43: {agent: agent_1, tick: 106}
  task_44: {agent: agent_4, tick: 554}
  task_45: {agent: agent_4, tick: 396}
  task_46: {agent: agent_1, tick: 228}
  task_47: {agent: agent_4, tick: 475}
  task_48: {agent: agent_0, tick: 138}
  task_49: {agent: agent_5, tick: 339}
  task_50: {agent: agent_5, tick: 373}
  task_51: {agent: agent_9, tick: 135}
  task_52: {agent: agent_9, tick: 116}
  task_53: {agent: agent_3, tick: 459}
  task_54: {agent: agent_9, tick: 71}
  task_55: {agent: agent_4, tick: 109}
  task_56: {agent: agent_3, tick: 632}
  task_57: {agent: agent_3, tick: 259}
  task_58: {agent: agent_3, tick: 411}
  task_59: {agent: agent_3, tick: 360}
  task_60: {agent: agent_0, tick: 448}
  task_61: {agent: agent_0, tick: 313}
  task_62: {agent: agent_7, tick: 223}
  task_63: {agent: agent_7, tick: 311}
  task_64: {agent: agent_6, tick: 535}
  task_65: {agent: agent_5, tick: 638}
  task_66: {agent: agent_1, tick: 524}
  task_67: {agent: agent_9, tick: 689}
  task_68: {agent: agent_0, tick: 398}
  task_69: {agent: agent_5, tick: 142}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 578}
  task_72: {agent: agent_1, tick: 378}
  task_73: {agent: agent_4, tick: 661}
  task_74: {agent: agent_3, tick: 100}
  task_75: {agent: agent_3, tick: 202}
  task_76: {agent: agent_5, tick: 109}
  task_77: {agent: agent_6, tick: 189}
  task_78: {agent: agent_2, tick: 578}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_5, tick: 792}
  task_81: {agent: agent_0, tick: 31}
  task_82: {agent: agent_5, tick: 218}
  task_83: {agent: agent_9, tick: 601}
  task_84: {agent: agent_2, tick: 272}
  task_85: {agent: agent_9, tick: 292}
  task_86: {agent: agent_4, tick: 343}
  task_87: {agent: agent_1, tick: 433}
  task_88: {agent: agent_5, tick: 688}
  task_89: {agent: agent_6, tick: 258}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_6, tick: 408}
  task_92: {agent: agent_9, tick: 651}
  task_93: {agent: agent_6, tick: 439}
  task_94: {agent: agent_6, tick: 578}
  task_95: {agent: agent_5, tick: 717}
  task_96: {agent: agent_7, tick: 574}
  task_97: {agent: agent_9, tick: 376}
  task_98: {agent: agent_5, tick: 488}
  task_99: {agent: agent_4, tick: 311}
wall_time_s: 0.12659143
