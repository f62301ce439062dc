mission: problem_2
approach: planner
seed: 122008
makespan_ticks: 803
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 167, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 436, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 382}
  task_1: {agent: agent_0, tick: 468}
  task_2: {agent: agent_6, tick: 394}
  task_3: {agent: agent_2, tick: 293}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_6, tick: 304}
  task_6: {agent: agent_7, tick: 271}
  task_7: {agent: agent_0, tick: 758}
  task_8: {agent: agent_0, tick: 613}
  task_9: {agent: agent_8, tick: 713}
  task_10: {agent: agent_1, tick: 659}
  task_11: {agent: agent_4, tick: 643}
  task_12: {agent: agent_8, tick: 398}
  task_13: {agent: agent_0, tick: 412}
  task_14: {agent: agent_2, tick: 257}
  task_15: {agent: agent_5, tick: 539}
  task_16: {agent: agent_5, tick: 106}
  task_17: {agent: agent_7, tick: 371}
  task_18: {agent: agent_0, tick: 367}
  task_19: {agent: agent_5, tick: 404}
  task_20: {agent: agent_8, tick: 333}
  task_21: {agent: agent_4, tick: 548}
  task_22: {agent: agent_6, tick: 363}
  task_23: {agent: agent_1, tick: 389}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_2, tick: 30}
  task_26: {agent: agent_4, tick: 386}
  task_27: {agent: agent_4, tick: 74}
  task_28: {agent: agent_2, tick: 487}
  task_29: {agent: agent_0, tick: 127}
  task_30: {agent: agent_2, tick: 118}
  task_31: {agent: agent_7, tick: 781}
  task_32: {agent: agent_4, tick: 146}
  task_33: {agent: agent_6, tick: 155}
  task_34: {agent: agent_3, tick: 220}
  task_35: {agent: agent_3, tick: 251}
  task_36: {agent: agent_5, tick: 794}
  task_37: {agent: agent_8, tick: 429}
  task_38: {agent: agent_5, tick: 58}
  task_39: {agent: agent_3, tick: 706}
  task_40: {agent: agent_4, tick: 429}
  task_41: {agent: agent_0, tick: 782}
  task_42: {agent: agent_5, tick: 607}
  task_43: {agent: agent_7, tick: 644}
  task_44: {agent: agent_8, tick: 496}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 205}
  task_47: {agent: agent_6, tick: 78}
  task_48: {agent: agent_0, tick: 431}
  task_49: {agent: agent_8, tick: 770}
  task_50: {agent: agent_4, tick: 52}
  task_51: {agent: agent_0, tick: 217}
  task_52: {agent: agent_8, tick: 552}
  task_53: {agent: agent_6, tick: 247}
  task_54: {agent: agent_7, tick: 691}
  task_55: {agent: agent_8, tick: 612}
  task_56: {agent: agent_4, tick: 592}
  task_57: {agent: agent_2, tick: 598}
  task_58: {agent: agent_4, tick: 277}
  task_59: {agent: agent_4, tick: 338}
  task_60: {agent: agent_0, tick: 272}
  task_61: {agent: agent_0, tick: 559}
  task_62: {agent: agent_1, tick: 554}
  task_63: {agent: agent_1, tick: 251}
  task_64: {agent: agent_5, tick: 712}
  task_65: {agent: agent_5, tick: 202}
  task_66: {agent: agent_1, tick: 121}
  task_67: {agent: agent_7, tick: 427}
  task_68: {agent: agent_1, tick: 747}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_2, tick: 388}
  task_71: {agent: agent_0, tick: 687}
  task_72: {agent: agent_1, tick: 80}
  task_73: {agent: agent_3, tick: 74}
  task_74: {agent: agent_4, tick: 704}
  task_75: {agent: agent_3, tick: 144}
  task_76: {agent: agent_8, tick: 109}
  task_77: {agent: agent_2, tick: 545}
  task_78: {agent: agent_3, tick: 786}
  task_79: {agent: agent_3, tick: 298}
  task_80: {agent: agent_5, tick: 277}
  task_81: {agent: agent_8, tick: 218}
  task_82: {agent: agent_3, tick: 496}
  task_83: {agent: agent_8, tick: 144}
  task_84: {agent: agent_2, tick: 708}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_3, tick: 627}
  task_87: {agent: agent_7, tick: 326}
  task_88: {agent: agent_5, tick: 321}
  task_89: {agent: agent_2, tick: 354}
  task_90: {agent: agent_2, tick: 802}
  task_91: {agent: agent_4, tick: 793}
  task_92: {agent: agent_4, tick: 122}
  task_93: {agent: agent_2, tick: 89}
  task_94: {agent: agent_5, tick: 754}
  task_95: {agent: agent_8, tick: 252}
  task_96: {agent: agent_7, tick: 562}
  task_97: {agent: agent_1, tick: 421}
  task_98: {agent: agent_3, tick: 431}
  task_99: {agent: agent_3, tick: 594}
wall_time_s: 0.367414112
