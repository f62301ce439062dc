mission: problem_2
approach: planner
seed: 122008
makespan_ticks: 823
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 167, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 446, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 392}
  task_1: {agent: agent_0, tick: 488}
  task_2: {agent: agent_6, tick: 404}
  task_3: {agent: agent_2, tick: 303}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_6, tick: 314}
  task_6: {agent: agent_7, tick: 281}
  task_7: {agent: agent_0, tick: 778}
  task_8: {agent: agent_0, tick: 633}
  task_9: {agent: agent_8, tick: 733}
  task_10: {agent: agent_1, tick: 679}
  task_11: {agent: agent_4, tick: 663}
  task_12: {agent: agent_8, tick: 408}
  task_13: {agent: agent_0, tick: 422}
  task_14: {agent: agent_2, tick: 267}
  task_15: {agent: agent_5, tick: 559}
  task_16: {agent: agent_5, tick: 106}
  task_17: {agent: agent_7, tick: 381}
  task_18: {agent: agent_0, tick: 377}
  task_19: {agent: agent_5, tick: 414}
  task_20: {agent: agent_8, tick: 343}
  task_21: {agent: agent_4, tick: 568}
  task_22: {agent: agent_6, tick: 373}
  task_23: {agent: agent_1, tick: 399}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_2, tick: 30}
  task_26: {agent: agent_4, tick: 396}
  task_27: {agent: agent_4, tick: 74}
  task_28: {agent: agent_2, tick: 507}
  task_29: {agent: agent_0, tick: 127}
  task_30: {agent: agent_2, tick: 118}
  task_31: {agent: agent_7, tick: 801}
  task_32: {agent: agent_4, tick: 146}
  task_33: {agent: agent_6, tick: 155}
  task_34: {agent: agent_3, tick: 230}
  task_35: {agent: agent_3, tick: 261}
  task_36: {agent: agent_5, tick: 814}
  task_37: {agent: agent_8, tick: 439}
  task_38: {agent: agent_5, tick: 58}
  task_39: {agent: agent_3, tick: 726}
  task_40: {agent: agent_4, tick: 439}
  task_41: {agent: agent_0, tick: 802}
  task_42: {agent: agent_5, tick: 627}
  task_43: {agent: agent_7, tick: 664}
  task_44: {agent: agent_8, tick: 516}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 215}
  task_47: {agent: agent_6, tick: 78}
  task_48: {agent: agent_0, tick: 441}
  task_49: {agent: agent_8, tick: 790}
  task_50: {agent: agent_4, tick: 52}
  task_51: {agent: agent_0, tick: 227}
  task_52: {agent: agent_8, tick: 572}
  task_53: {agent: agent_6, tick: 257}
  task_54: {agent: agent_7, tick: 711}
  task_55: {agent: agent_8, tick: 632}
  task_56: {agent: agent_4, tick: 612}
  task_57: {agent: agent_2, tick: 618}
  task_58: {agent: agent_4, tick: 287}
  task_59: {agent: agent_4, tick: 348}
  task_60: {agent: agent_0, tick: 282}
  task_61: {agent: agent_0, tick: 579}
  task_62: {agent: agent_1, tick: 574}
  task_63: {agent: agent_1, tick: 261}
  task_64: {agent: agent_5, tick: 732}
  task_65: {agent: agent_5, tick: 212}
  task_66: {agent: agent_1, tick: 121}
  task_67: {agent: agent_7, tick: 437}
  task_68: {agent: agent_1, tick: 767}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_2, tick: 398}
  task_71: {agent: agent_0, tick: 707}
  task_72: {agent: agent_1, tick: 80}
  task_73: {agent: agent_3, tick: 74}
  task_74: {agent: agent_4, tick: 724}
  task_75: {agent: agent_3, tick: 144}
  task_76: {agent: agent_8, tick: 109}
  task_77: {agent: agent_2, tick: 565}
  task_78: {agent: agent_3, tick: 806}
  task_79: {agent: agent_3, tick: 308}
  task_80: {agent: agent_5, tick: 287}
  task_81: {agent: agent_8, tick: 228}
  task_82: {agent: agent_3, tick: 516}
  task_83: {agent: agent_8, tick: 144}
  task_84: {agent: agent_2, tick: 728}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_3, tick: 647}
  task_87: {agent: agent_7, tick: 336}
  task_88: {agent: agent_5, tick: 331}
  task_89: {agent: agent_2, tick: 364}
  task_90: {agent: agent_2, tick: 822}
  task_91: {agent: agent_4, tick: 813}
  task_92: {agent: agent_4, tick: 122}
  task_93: {agent: agent_2, tick: 89}
  task_94: {agent: agent_5, tick: 774}
  task_95: {agent: agent_8, tick: 262}
  task_96: {agent: agent_7, tick: 582}
  task_97: {agent: agent_1, tick: 431}
  task_98: {agent: agent_3, tick: 441}
  task_99: {agent: agent_3, tick: 614}
wall_time_s: 0.374696711
