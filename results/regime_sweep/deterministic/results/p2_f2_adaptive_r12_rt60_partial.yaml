mission: problem_2
approach: adaptive
seed: 122012
makespan_ticks: 783
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 219, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_8, tick: 620, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 1, agents: 1}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 467}
  task_1: {agent: agent_9, tick: 353}
  task_2: {agent: agent_2, tick: 511}
  task_3: {agent: agent_6, tick: 513}
  task_4: {agent: agent_7, tick: 408}
  task_5: {agent: agent_6, tick: 427}
  task_6: {agent: agent_0, tick: 582}
  task_7: {agent: agent_7, tick: 60}
  task_8: {agent: agent_4, tick: 632}
  task_9: {agent: agent_7, tick: 350}
  task_10: {agent: agent_1, tick: 553}
  task_11: {agent: agent_5, tick: 605}
  task_12: {agent: agent_8, tick: 369}
  task_13: {agent: agent_9, tick: 515}
  task_14: {agent: agent_5, tick: 197}
  task_15: {agent: agent_4, tick: 351}
  task_16: {agent: agent_5, tick: 165}
  task_17: {agent: agent_1, tick: 77}
  task_18: {agent: agent_0, tick: 361}
  task_19: {agent: agent_8, tick: 592}
  task_20: {agent: agent_3, tick: 571}
  task_21: {agent: agent_5, tick: 707}
  task_22: {agent: agent_0, tick: 482}
  task_23: {agent: agent_1, tick: 426}
  task_24: {agent: agent_7, tick: 515}
  task_25: {agent: agent_3, tick: 305}
  task_26: {agent: agent_6, tick: 323}
  task_27: {agent: agent_4, tick: 478}
  task_28: {agent: agent_6, tick: 72}
  task_29: {agent: agent_3, tick: 503}
  task_30: {agent: agent_2, tick: 166}
  task_31: {agent: agent_1, tick: 349}
  task_32: {agent: agent_4, tick: 375}
  task_33: {agent: agent_2, tick: 698}
  task_34: {agent: agent_5, tick: 433}
  task_35: {agent: agent_5, tick: 345}
  task_36: {agent: agent_5, tick: 465}
  task_37: {agent: agent_9, tick: 29}
  task_38: {agent: agent_6, tick: 692}
  task_39: {agent: agent_6, tick: 136}
  task_40: {agent: agent_5, tick: 92}
  task_41: {agent: agent_7, tick: 127}
  task_42: {agent: agent_2, tick: 405}
  task_43: {agent: agent_9, tick: 652}
  task_44: {agent: agent_8, tick: 321}
  task_45: {agent: agent_8, tick: 156}
  task_46: {agent: agent_9, tick: 322}
  task_47: {agent: agent_0, tick: 88}
  task_48: {agent: agent_9, tick: 534}
  task_49: {agent: agent_4, tick: 684}
  task_50: {agent: agent_4, tick: 514}
  task_51: {agent: agent_9, tick: 189}
  task_52: {agent: agent_9, tick: 216}
  task_53: {agent: agent_0, tick: 196}
  task_54: {agent: agent_0, tick: 124}
  task_55: {agent: agent_3, tick: 66}
  task_56: {agent: agent_5, tick: 652}
  task_57: {agent: agent_3, tick: 633}
  task_58: {agent: agent_5, tick: 58}
  task_59: {agent: agent_2, tick: 634}
  task_60: {agent: agent_9, tick: 474}
  task_61: {agent: agent_4, tick: 577}
  task_62: {agent: agent_7, tick: 99}
  task_63: {agent: agent_1, tick: 622}
  task_64: {agent: agent_5, tick: 558}
  task_65: {agent: agent_3, tick: 439}
  task_66: {agent: agent_7, tick: 28}
  task_67: {agent: agent_0, tick: 703}
  task_68: {agent: agent_7, tick: 214}
  task_69: {agent: agent_4, tick: 38}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 135}
  task_72: {agent: agent_5, tick: 214}
  task_73: {agent: agent_3, tick: 690}
  task_74: {agent: agent_5, tick: 782}
  task_75: {agent: agent_5, tick: 384}
  task_76: {agent: agent_3, tick: 135}
  task_77: {agent: agent_6, tick: 648}
  task_78: {agent: agent_6, tick: 216}
  task_79: {agent: agent_5, tick: 115}
  task_80: {agent: agent_8, tick: 78}
  task_81: {agent: agent_9, tick: 696}
  task_82: {agent: agent_4, tick: 450}
  task_83: {agent: agent_4, tick: 395}
  task_84: {agent: agent_3, tick: 380}
  task_85: {agent: agent_0, tick: 424}
  task_86: {agent: agent_8, tick: 188}
  task_87: {agent: agent_0, tick: 637}
  task_88: {agent: agent_4, tick: 115}
  task_89: {agent: agent_6, tick: 574}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 414}
  task_92: {agent: agent_3, tick: 210}
  task_93: {agent: agent_2, tick: 137}
  task_94: {agent: agent_5, tick: 514}
  task_95: {agent: agent_4, tick: 144}
  task_96: {agent: agent_1, tick: 170}
  task_97: {agent: agent_0, tick: 300}
  task_98: {agent: agent_8, tick: 516}
  task_99: {agent: agent_4, tick: 207}
wall_time_s: 0.238572434
