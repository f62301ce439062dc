mission: problem_2
approach: glocal
seed: 122012
makespan_ticks: 870
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 219, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_8, tick: 488, repaired_by: agents, cause: injected, kind: partial, capability: camera}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 375}
  task_1: {agent: agent_7, tick: 236}
  task_2: {agent: agent_4, tick: 869}
  task_3: {agent: agent_6, tick: 533}
  task_4: {agent: agent_1, tick: 238}
  task_5: {agent: agent_2, tick: 338}
  task_6: {agent: agent_1, tick: 299}
  task_7: {agent: agent_7, tick: 60}
  task_8: {agent: agent_9, tick: 387}
  task_9: {agent: agent_9, tick: 436}
  task_10: {agent: agent_9, tick: 334}
  task_11: {agent: agent_4, tick: 836}
  task_12: {agent: agent_0, tick: 554}
  task_13: {agent: agent_4, tick: 687}
  task_14: {agent: agent_5, tick: 197}
  task_15: {agent: agent_4, tick: 397}
  task_16: {agent: agent_5, tick: 165}
  task_17: {agent: agent_1, tick: 77}
  task_18: {agent: agent_9, tick: 587}
  task_19: {agent: agent_8, tick: 387}
  task_20: {agent: agent_6, tick: 492}
  task_21: {agent: agent_4, tick: 741}
  task_22: {agent: agent_9, tick: 645}
  task_23: {agent: agent_1, tick: 399}
  task_24: {agent: agent_7, tick: 339}
  task_25: {agent: agent_3, tick: 247}
  task_26: {agent: agent_0, tick: 510}
  task_27: {agent: agent_4, tick: 439}
  task_28: {agent: agent_6, tick: 72}
  task_29: {agent: agent_4, tick: 268}
  task_30: {agent: agent_2, tick: 166}
  task_31: {agent: agent_9, tick: 514}
  task_32: {agent: agent_4, tick: 570}
  task_33: {agent: agent_6, tick: 328}
  task_34: {agent: agent_8, tick: 504}
  task_35: {agent: agent_5, tick: 507}
  task_36: {agent: agent_8, tick: 536}
  task_37: {agent: agent_9, tick: 29}
  task_38: {agent: agent_6, tick: 434}
  task_39: {agent: agent_6, tick: 136}
  task_40: {agent: agent_5, tick: 92}
  task_41: {agent: agent_7, tick: 127}
  task_42: {agent: agent_4, tick: 360}
  task_43: {agent: agent_1, tick: 522}
  task_44: {agent: agent_8, tick: 263}
  task_45: {agent: agent_8, tick: 156}
  task_46: {agent: agent_7, tick: 472}
  task_47: {agent: agent_0, tick: 88}
  task_48: {agent: agent_9, tick: 470}
  task_49: {agent: agent_4, tick: 512}
  task_50: {agent: agent_4, tick: 546}
  task_51: {agent: agent_9, tick: 189}
  task_52: {agent: agent_9, tick: 216}
  task_53: {agent: agent_0, tick: 196}
  task_54: {agent: agent_0, tick: 124}
  task_55: {agent: agent_3, tick: 66}
  task_56: {agent: agent_4, tick: 785}
  task_57: {agent: agent_6, tick: 260}
  task_58: {agent: agent_5, tick: 58}
  task_59: {agent: agent_2, tick: 440}
  task_60: {agent: agent_0, tick: 379}
  task_61: {agent: agent_3, tick: 308}
  task_62: {agent: agent_7, tick: 99}
  task_63: {agent: agent_7, tick: 569}
  task_64: {agent: agent_2, tick: 233}
  task_65: {agent: agent_5, tick: 414}
  task_66: {agent: agent_7, tick: 28}
  task_67: {agent: agent_1, tick: 590}
  task_68: {agent: agent_7, tick: 214}
  task_69: {agent: agent_4, tick: 38}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 135}
  task_72: {agent: agent_5, tick: 214}
  task_73: {agent: agent_0, tick: 469}
  task_74: {agent: agent_5, tick: 559}
  task_75: {agent: agent_5, tick: 599}
  task_76: {agent: agent_3, tick: 135}
  task_77: {agent: agent_6, tick: 390}
  task_78: {agent: agent_6, tick: 216}
  task_79: {agent: agent_5, tick: 115}
  task_80: {agent: agent_8, tick: 78}
  task_81: {agent: agent_6, tick: 598}
  task_82: {agent: agent_2, tick: 601}
  task_83: {agent: agent_4, tick: 420}
  task_84: {agent: agent_2, tick: 544}
  task_85: {agent: agent_0, tick: 294}
  task_86: {agent: agent_8, tick: 188}
  task_87: {agent: agent_7, tick: 424}
  task_88: {agent: agent_4, tick: 115}
  task_89: {agent: agent_5, tick: 268}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_4, tick: 648}
  task_92: {agent: agent_3, tick: 210}
  task_93: {agent: agent_2, tick: 137}
  task_94: {agent: agent_2, tick: 276}
  task_95: {agent: agent_4, tick: 144}
  task_96: {agent: agent_1, tick: 170}
  task_97: {agent: agent_0, tick: 232}
  task_98: {agent: agent_5, tick: 341}
  task_99: {agent: agent_4, tick: 207}
wall_time_s: 0.122841988
