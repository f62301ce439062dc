mission: problem_2
approach: planner
seed: 122008
makespan_ticks: 710
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 167, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_6, tick: 418, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 330}
  task_1: {agent: agent_7, tick: 659}
  task_2: {agent: agent_2, tick: 709}
  task_3: {agent: agent_4, tick: 477}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_2, tick: 673}
  task_6: {agent: agent_0, tick: 236}
  task_7: {agent: agent_7, tick: 369}
  task_8: {agent: agent_9, tick: 595}
  task_9: {agent: agent_1, tick: 326}
  task_10: {agent: agent_1, tick: 378}
  task_11: {agent: agent_3, tick: 226}
  task_12: {agent: agent_6, tick: 205}
  task_13: {agent: agent_9, tick: 222}
  task_14: {agent: agent_6, tick: 263}
  task_15: {agent: agent_8, tick: 394}
  task_16: {agent: agent_5, tick: 106}
  task_17: {agent: agent_7, tick: 475}
  task_18: {agent: agent_4, tick: 695}
  task_19: {agent: agent_5, tick: 707}
  task_20: {agent: agent_6, tick: 322}
  task_21: {agent: agent_3, tick: 328}
  task_22: {agent: agent_0, tick: 682}
  task_23: {agent: agent_0, tick: 412}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_2, tick: 30}
  task_26: {agent: agent_0, tick: 515}
  task_27: {agent: agent_4, tick: 74}
  task_28: {agent: agent_6, tick: 464}
  task_29: {agent: agent_0, tick: 127}
  task_30: {agent: agent_2, tick: 118}
  task_31: {agent: agent_0, tick: 335}
  task_32: {agent: agent_4, tick: 146}
  task_33: {agent: agent_6, tick: 155}
  task_34: {agent: agent_3, tick: 594}
  task_35: {agent: agent_3, tick: 376}
  task_36: {agent: agent_3, tick: 551}
  task_37: {agent: agent_0, tick: 543}
  task_38: {agent: agent_5, tick: 58}
  task_39: {agent: agent_3, tick: 702}
  task_40: {agent: agent_4, tick: 520}
  task_41: {agent: agent_7, tick: 516}
  task_42: {agent: agent_2, tick: 336}
  task_43: {agent: agent_7, tick: 332}
  task_44: {agent: agent_4, tick: 296}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 596}
  task_47: {agent: agent_6, tick: 78}
  task_48: {agent: agent_9, tick: 241}
  task_49: {agent: agent_5, tick: 320}
  task_50: {agent: agent_4, tick: 52}
  task_51: {agent: agent_9, tick: 365}
  task_52: {agent: agent_4, tick: 235}
  task_53: {agent: agent_4, tick: 622}
  task_54: {agent: agent_1, tick: 521}
  task_55: {agent: agent_4, tick: 588}
  task_56: {agent: agent_3, tick: 273}
  task_57: {agent: agent_5, tick: 529}
  task_58: {agent: agent_5, tick: 584}
  task_59: {agent: agent_2, tick: 535}
  task_60: {agent: agent_0, tick: 289}
  task_61: {agent: agent_9, tick: 646}
  task_62: {agent: agent_7, tick: 256}
  task_63: {agent: agent_1, tick: 262}
  task_64: {agent: agent_2, tick: 209}
  task_65: {agent: agent_5, tick: 197}
  task_66: {agent: agent_1, tick: 121}
  task_67: {agent: agent_1, tick: 187}
  task_68: {agent: agent_7, tick: 636}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_6, tick: 488}
  task_71: {agent: agent_9, tick: 310}
  task_72: {agent: agent_1, tick: 80}
  task_73: {agent: agent_3, tick: 74}
  task_74: {agent: agent_3, tick: 507}
  task_75: {agent: agent_3, tick: 144}
  task_76: {agent: agent_8, tick: 109}
  task_77: {agent: agent_6, tick: 387}
  task_78: {agent: agent_4, tick: 366}
  task_79: {agent: agent_5, tick: 611}
  task_80: {agent: agent_8, tick: 560}
  task_81: {agent: agent_8, tick: 497}
  task_82: {agent: agent_2, tick: 382}
  task_83: {agent: agent_8, tick: 144}
  task_84: {agent: agent_6, tick: 697}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_8, tick: 700}
  task_87: {agent: agent_1, tick: 596}
  task_88: {agent: agent_6, tick: 545}
  task_89: {agent: agent_6, tick: 622}
  task_90: {agent: agent_5, tick: 398}
  task_91: {agent: agent_9, tick: 503}
  task_92: {agent: agent_4, tick: 122}
  task_93: {agent: agent_2, tick: 89}
  task_94: {agent: agent_2, tick: 611}
  task_95: {agent: agent_8, tick: 210}
  task_96: {agent: agent_1, tick: 681}
  task_97: {agent: agent_0, tick: 626}
  task_98: {agent: agent_8, tick: 633}
  task_99: {agent: agent_8, tick: 273}
wall_time_s: 0.413488555
