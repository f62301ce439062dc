mission: problem_2
approach: adaptive
seed: 122004
makespan_ticks: 786
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 343, repaired_by: agents, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_5, tick: 520, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 476}
  task_1: {agent: agent_1, tick: 298}
  task_2: {agent: agent_2, tick: 223}
  task_3: {agent: agent_3, tick: 449}
  task_4: {agent: agent_7, tick: 166}
  task_5: {agent: agent_2, tick: 295}
  task_6: {agent: agent_1, tick: 570}
  task_7: {agent: agent_7, tick: 95}
  task_8: {agent: agent_9, tick: 590}
  task_9: {agent: agent_1, tick: 162}
  task_10: {agent: agent_1, tick: 113}
  task_11: {agent: agent_8, tick: 250}
  task_12: {agent: agent_9, tick: 162}
  task_13: {agent: agent_9, tick: 367}
  task_14: {agent: agent_3, tick: 483}
  task_15: {agent: agent_5, tick: 374}
  task_16: {agent: agent_5, tick: 56}
  task_17: {agent: agent_7, tick: 396}
  task_18: {agent: agent_0, tick: 422}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_6, tick: 405}
  task_21: {agent: agent_8, tick: 368}
  task_22: {agent: agent_0, tick: 502}
  task_23: {agent: agent_0, tick: 564}
  task_24: {agent: agent_1, tick: 480}
  task_25: {agent: agent_3, tick: 785}
  task_26: {agent: agent_3, tick: 287}
  task_27: {agent: agent_8, tick: 506}
  task_28: {agent: agent_2, tick: 520}
  task_29: {agent: agent_6, tick: 463}
  task_30: {agent: agent_2, tick: 166}
  task_31: {agent: agent_8, tick: 269}
  task_32: {agent: agent_8, tick: 520}
  task_33: {agent: agent_3, tick: 402}
  task_34: {agent: agent_4, tick: 122}
  task_35: {agent: agent_4, tick: 69}
  task_36: {agent: agent_8, tick: 200}
  task_37: {agent: agent_9, tick: 193}
  task_38: {agent: agent_2, tick: 469}
  task_39: {agent: agent_4, tick: 508}
  task_40: {agent: agent_2, tick: 413}
  task_41: {agent: agent_7, tick: 306}
  task_42: {agent: agent_6, tick: 189}
  task_43: {agent: agent_7, tick: 59}
  task_44: {agent: agent_3, tick: 324}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_1, tick: 267}
  task_47: {agent: agent_9, tick: 112}
  task_48: {agent: agent_8, tick: 391}
  task_49: {agent: agent_8, tick: 474}
  task_50: {agent: agent_5, tick: 317}
  task_51: {agent: agent_4, tick: 36}
  task_52: {agent: agent_3, tick: 26}
  task_53: {agent: agent_0, tick: 585}
  task_54: {agent: agent_1, tick: 379}
  task_55: {agent: agent_3, tick: 86}
  task_56: {agent: agent_8, tick: 313}
  task_57: {agent: agent_5, tick: 160}
  task_58: {agent: agent_5, tick: 127}
  task_59: {agent: agent_5, tick: 224}
  task_60: {agent: agent_0, tick: 327}
  task_61: {agent: agent_9, tick: 536}
  task_62: {agent: agent_7, tick: 551}
  task_63: {agent: agent_7, tick: 246}
  task_64: {agent: agent_6, tick: 294}
  task_65: {agent: agent_6, tick: 53}
  task_66: {agent: agent_7, tick: 134}
  task_67: {agent: agent_7, tick: 514}
  task_68: {agent: agent_1, tick: 238}
  task_69: {agent: agent_3, tick: 660}
  task_70: {agent: agent_4, tick: 249}
  task_71: {agent: agent_0, tick: 252}
  task_72: {agent: agent_7, tick: 346}
  task_73: {agent: agent_3, tick: 247}
  task_74: {agent: agent_3, tick: 152}
  task_75: {agent: agent_4, tick: 164}
  task_76: {agent: agent_8, tick: 588}
  task_77: {agent: agent_2, tick: 578}
  task_78: {agent: agent_4, tick: 588}
  task_79: {agent: agent_8, tick: 120}
  task_80: {agent: agent_4, tick: 402}
  task_81: {agent: agent_0, tick: 100}
  task_82: {agent: agent_6, tick: 124}
  task_83: {agent: agent_3, tick: 746}
  task_84: {agent: agent_3, tick: 731}
  task_85: {agent: agent_9, tick: 315}
  task_86: {agent: agent_4, tick: 284}
  task_87: {agent: agent_7, tick: 448}
  task_88: {agent: agent_4, tick: 335}
  task_89: {agent: agent_3, tick: 539}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 448}
  task_92: {agent: agent_0, tick: 189}
  task_93: {agent: agent_2, tick: 137}
  task_94: {agent: agent_2, tick: 343}
  task_95: {agent: agent_5, tick: 518}
  task_96: {agent: agent_9, tick: 45}
  task_97: {agent: agent_0, tick: 446}
  task_98: {agent: agent_5, tick: 441}
  task_99: {agent: agent_3, tick: 612}
wall_time_s: 0.166599284
