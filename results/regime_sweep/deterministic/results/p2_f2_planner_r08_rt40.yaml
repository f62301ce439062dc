mission: problem_2
approach: planner
seed: 122008
makespan_ticks: 863
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 167, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 466, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 412}
  task_1: {agent: agent_0, tick: 528}
  task_2: {agent: agent_6, tick: 424}
  task_3: {agent: agent_2, tick: 323}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_6, tick: 334}
  task_6: {agent: agent_7, tick: 301}
  task_7: {agent: agent_0, tick: 818}
  task_8: {agent: agent_0, tick: 673}
  task_9: {agent: agent_8, tick: 773}
  task_10: {agent: agent_1, tick: 719}
  task_11: {agent: agent_4, tick: 703}
  task_12: {agent: agent_8, tick: 428}
  task_13: {agent: agent_0, tick: 442}
  task_14: {agent: agent_2, tick: 287}
  task_15: {agent: agent_5, tick: 599}
  task_16: {agent: agent_5, tick: 106}
  task_17: {agent: agent_7, tick: 401}
  task_18: {agent: agent_0, tick: 397}
  task_19: {agent: agent_5, tick: 434}
  task_20: {agent: agent_8, tick: 363}
  task_21: {agent: agent_4, tick: 608}
  task_22: {agent: agent_6, tick: 393}
  task_23: {agent: agent_1, tick: 419}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_2, tick: 30}
  task_26: {agent: agent_4, tick: 416}
  task_27: {agent: agent_4, tick: 74}
  task_28: {agent: agent_2, tick: 547}
  task_29: {agent: agent_0, tick: 127}
  task_30: {agent: agent_2, tick: 118}
  task_31: {agent: agent_7, tick: 841}
  task_32: {agent: agent_4, tick: 146}
  task_33: {agent: agent_6, tick: 155}
  task_34: {agent: agent_3, tick: 250}
  task_35: {agent: agent_3, tick: 281}
  task_36: {agent: agent_5, tick: 854}
  task_37: {agent: agent_8, tick: 459}
  task_38: {agent: agent_5, tick: 58}
  task_39: {agent: agent_3, tick: 766}
  task_40: {agent: agent_4, tick: 459}
  task_41: {agent: agent_0, tick: 842}
  task_42: {agent: agent_5, tick: 667}
  task_43: {agent: agent_7, tick: 704}
  task_44: {agent: agent_8, tick: 556}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 235}
  task_47: {agent: agent_6, tick: 78}
  task_48: {agent: agent_0, tick: 461}
  task_49: {agent: agent_8, tick: 830}
  task_50: {agent: agent_4, tick: 52}
  task_51: {agent: agent_0, tick: 247}
  task_52: {agent: agent_8, tick: 612}
  task_53: {agent: agent_6, tick: 277}
  task_54: {agent: agent_7, tick: 751}
  task_55: {agent: agent_8, tick: 672}
  task_56: {agent: agent_4, tick: 652}
  task_57: {agent: agent_2, tick: 658}
  task_58: {agent: agent_4, tick: 307}
  task_59: {agent: agent_4, tick: 368}
  task_60: {agent: agent_0, tick: 302}
  task_61: {agent: agent_0, tick: 619}
  task_62: {agent: agent_1, tick: 614}
  task_63: {agent: agent_1, tick: 281}
  task_64: {agent: agent_5, tick: 772}
  task_65: {agent: agent_5, tick: 232}
  task_66: {agent: agent_1, tick: 121}
  task_67: {agent: agent_7, tick: 457}
  task_68: {agent: agent_1, tick: 807}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_2, tick: 418}
  task_71: {agent: agent_0, tick: 747}
  task_72: {agent: agent_1, tick: 80}
  task_73: {agent: agent_3, tick: 74}
  task_74: {agent: agent_4, tick: 764}
  task_75: {agent: agent_3, tick: 144}
  task_76: {agent: agent_8, tick: 109}
  task_77: {agent: agent_2, tick: 605}
  task_78: {agent: agent_3, tick: 846}
  task_79: {agent: agent_3, tick: 328}
  task_80: {agent: agent_5, tick: 307}
  task_81: {agent: agent_8, tick: 248}
  task_82: {agent: agent_3, tick: 556}
  task_83: {agent: agent_8, tick: 144}
  task_84: {agent: agent_2, tick: 768}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_3, tick: 687}
  task_87: {agent: agent_7, tick: 356}
  task_88: {agent: agent_5, tick: 351}
  task_89: {agent: agent_2, tick: 384}
  task_90: {agent: agent_2, tick: 862}
  task_91: {agent: agent_4, tick: 853}
  task_92: {agent: agent_4, tick: 122}
  task_93: {agent: agent_2, tick: 89}
  task_94: {agent: agent_5, tick: 814}
  task_95: {agent: agent_8, tick: 282}
  task_96: {agent: agent_7, tick: 622}
  task_97: {agent: agent_1, tick: 451}
  task_98: {agent: agent_3, tick: 461}
  task_99: {agent: agent_3, tick: 654}
wall_time_s: 0.378031759
