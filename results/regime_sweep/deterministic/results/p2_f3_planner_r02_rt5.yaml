mission: problem_2
approach: planner
seed: 123002
makespan_ticks: 845
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 176, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 393, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 620, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_4, tick: 844}
  task_1: {agent: agent_1, tick: 217}
  task_2: {agent: agent_5, tick: 832}
  task_3: {agent: agent_5, tick: 316}
  task_4: {agent: agent_7, tick: 557}
  task_5: {agent: agent_2, tick: 687}
  task_6: {agent: agent_7, tick: 537}
  task_7: {agent: agent_0, tick: 800}
  task_8: {agent: agent_0, tick: 229}
  task_9: {agent: agent_7, tick: 317}
  task_10: {agent: agent_1, tick: 300}
  task_11: {agent: agent_3, tick: 729}
  task_12: {agent: agent_0, tick: 579}
  task_13: {agent: agent_4, tick: 297}
  task_14: {agent: agent_6, tick: 325}
  task_15: {agent: agent_4, tick: 119}
  task_16: {agent: agent_8, tick: 243}
  task_17: {agent: agent_1, tick: 166}
  task_18: {agent: agent_3, tick: 800}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_6, tick: 292}
  task_21: {agent: agent_5, tick: 789}
  task_22: {agent: agent_8, tick: 449}
  task_23: {agent: agent_8, tick: 512}
  task_24: {agent: agent_7, tick: 823}
  task_25: {agent: agent_6, tick: 95}
  task_26: {agent: agent_3, tick: 148}
  task_27: {agent: agent_4, tick: 139}
  task_28: {agent: agent_2, tick: 447}
  task_29: {agent: agent_0, tick: 717}
  task_30: {agent: agent_5, tick: 580}
  task_31: {agent: agent_1, tick: 387}
  task_32: {agent: agent_5, tick: 526}
  task_33: {agent: agent_6, tick: 584}
  task_34: {agent: agent_8, tick: 578}
  task_35: {agent: agent_4, tick: 449}
  task_36: {agent: agent_8, tick: 610}
  task_37: {agent: agent_3, tick: 108}
  task_38: {agent: agent_3, tick: 292}
  task_39: {agent: agent_2, tick: 336}
  task_40: {agent: agent_3, tick: 37}
  task_41: {agent: agent_7, tick: 601}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_7, tick: 701}
  task_44: {agent: agent_3, tick: 217}
  task_45: {agent: agent_9, tick: 148}
  task_46: {agent: agent_7, tick: 232}
  task_47: {agent: agent_9, tick: 69}
  task_48: {agent: agent_4, tick: 316}
  task_49: {agent: agent_4, tick: 708}
  task_50: {agent: agent_4, tick: 174}
  task_51: {agent: agent_8, tick: 279}
  task_52: {agent: agent_6, tick: 516}
  task_53: {agent: agent_8, tick: 533}
  task_54: {agent: agent_7, tick: 53}
  task_55: {agent: agent_5, tick: 260}
  task_56: {agent: agent_5, tick: 658}
  task_57: {agent: agent_3, tick: 75}
  task_58: {agent: agent_5, tick: 143}
  task_59: {agent: agent_5, tick: 92}
  task_60: {agent: agent_6, tick: 476}
  task_61: {agent: agent_0, tick: 126}
  task_62: {agent: agent_0, tick: 762}
  task_63: {agent: agent_0, tick: 295}
  task_64: {agent: agent_4, tick: 266}
  task_65: {agent: agent_5, tick: 423}
  task_66: {agent: agent_7, tick: 433}
  task_67: {agent: agent_0, tick: 377}
  task_68: {agent: agent_1, tick: 54}
  task_69: {agent: agent_5, tick: 346}
  task_70: {agent: agent_2, tick: 536}
  task_71: {agent: agent_0, tick: 474}
  task_72: {agent: agent_7, tick: 463}
  task_73: {agent: agent_6, tick: 725}
  task_74: {agent: agent_4, tick: 543}
  task_75: {agent: agent_4, tick: 487}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_2, tick: 505}
  task_78: {agent: agent_2, tick: 283}
  task_79: {agent: agent_5, tick: 20}
  task_80: {agent: agent_3, tick: 468}
  task_81: {agent: agent_3, tick: 488}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_3, tick: 546}
  task_84: {agent: agent_5, tick: 507}
  task_85: {agent: agent_6, tick: 841}
  task_86: {agent: agent_8, tick: 173}
  task_87: {agent: agent_1, tick: 121}
  task_88: {agent: agent_2, tick: 822}
  task_89: {agent: agent_3, tick: 349}
  task_90: {agent: agent_6, tick: 165}
  task_91: {agent: agent_4, tick: 389}
  task_92: {agent: agent_0, tick: 339}
  task_93: {agent: agent_4, tick: 595}
  task_94: {agent: agent_5, tick: 718}
  task_95: {agent: agent_3, tick: 390}
  task_96: {agent: agent_7, tick: 109}
  task_97: {agent: agent_8, tick: 342}
  task_98: {agent: agent_4, tick: 810}
  task_99: {agent: agent_8, tick: 140}
wall_time_s: 0.422227205
