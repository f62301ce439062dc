mission: problem_2
approach: glocal
seed: 123002
makespan_ticks: 686
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 176, repaired_by: agents, cause: injected, kind: partial, capability: camera}
  - {agent: agent_3, tick: 398, repaired_by: agents, cause: injected, kind: partial, capability: camera}
  - {agent: agent_8, tick: 627, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 3}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 346}
  task_1: {agent: agent_0, tick: 624}
  task_2: {agent: agent_2, tick: 567}
  task_3: {agent: agent_4, tick: 606}
  task_4: {agent: agent_1, tick: 178}
  task_5: {agent: agent_4, tick: 338}
  task_6: {agent: agent_9, tick: 256}
  task_7: {agent: agent_1, tick: 402}
  task_8: {agent: agent_0, tick: 180}
  task_9: {agent: agent_1, tick: 518}
  task_10: {agent: agent_1, tick: 570}
  task_11: {agent: agent_3, tick: 676}
  task_12: {agent: agent_3, tick: 192}
  task_13: {agent: agent_0, tick: 588}
  task_14: {agent: agent_2, tick: 194}
  task_15: {agent: agent_4, tick: 119}
  task_16: {agent: agent_8, tick: 240}
  task_17: {agent: agent_1, tick: 166}
  task_18: {agent: agent_0, tick: 417}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_6, tick: 428}
  task_21: {agent: agent_8, tick: 543}
  task_22: {agent: agent_0, tick: 475}
  task_23: {agent: agent_7, tick: 282}
  task_24: {agent: agent_7, tick: 209}
  task_25: {agent: agent_6, tick: 95}
  task_26: {agent: agent_3, tick: 148}
  task_27: {agent: agent_4, tick: 139}
  task_28: {agent: agent_2, tick: 309}
  task_29: {agent: agent_6, tick: 359}
  task_30: {agent: agent_2, tick: 511}
  task_31: {agent: agent_9, tick: 333}
  task_32: {agent: agent_8, tick: 324}
  task_33: {agent: agent_6, tick: 501}
  task_34: {agent: agent_3, tick: 477}
  task_35: {agent: agent_4, tick: 457}
  task_36: {agent: agent_3, tick: 433}
  task_37: {agent: agent_3, tick: 108}
  task_38: {agent: agent_2, tick: 351}
  task_39: {agent: agent_3, tick: 239}
  task_40: {agent: agent_3, tick: 37}
  task_41: {agent: agent_7, tick: 572}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_1, tick: 259}
  task_44: {agent: agent_3, tick: 270}
  task_45: {agent: agent_9, tick: 148}
  task_46: {agent: agent_9, tick: 293}
  task_47: {agent: agent_9, tick: 69}
  task_48: {agent: agent_4, tick: 205}
  task_49: {agent: agent_8, tick: 447}
  task_50: {agent: agent_4, tick: 174}
  task_51: {agent: agent_4, tick: 533}
  task_52: {agent: agent_4, tick: 560}
  task_53: {agent: agent_0, tick: 320}
  task_54: {agent: agent_7, tick: 53}
  task_55: {agent: agent_4, tick: 519}
  task_56: {agent: agent_8, tick: 587}
  task_57: {agent: agent_3, tick: 75}
  task_58: {agent: agent_5, tick: 143}
  task_59: {agent: agent_5, tick: 92}
  task_60: {agent: agent_0, tick: 283}
  task_61: {agent: agent_0, tick: 126}
  task_62: {agent: agent_1, tick: 316}
  task_63: {agent: agent_7, tick: 512}
  task_64: {agent: agent_4, tick: 270}
  task_65: {agent: agent_5, tick: 384}
  task_66: {agent: agent_7, tick: 385}
  task_67: {agent: agent_1, tick: 349}
  task_68: {agent: agent_1, tick: 54}
  task_69: {agent: agent_8, tick: 272}
  task_70: {agent: agent_5, tick: 537}
  task_71: {agent: agent_8, tick: 369}
  task_72: {agent: agent_7, tick: 415}
  task_73: {agent: agent_6, tick: 566}
  task_74: {agent: agent_4, tick: 436}
  task_75: {agent: agent_4, tick: 380}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_2, tick: 259}
  task_78: {agent: agent_3, tick: 341}
  task_79: {agent: agent_5, tick: 20}
  task_80: {agent: agent_5, tick: 459}
  task_81: {agent: agent_6, tick: 284}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_8, tick: 308}
  task_84: {agent: agent_5, tick: 245}
  task_85: {agent: agent_0, tick: 536}
  task_86: {agent: agent_8, tick: 173}
  task_87: {agent: agent_1, tick: 121}
  task_88: {agent: agent_5, tick: 503}
  task_89: {agent: agent_2, tick: 407}
  task_90: {agent: agent_6, tick: 165}
  task_91: {agent: agent_0, tick: 685}
  task_92: {agent: agent_6, tick: 218}
  task_93: {agent: agent_2, tick: 481}
  task_94: {agent: agent_3, tick: 521}
  task_95: {agent: agent_5, tick: 576}
  task_96: {agent: agent_7, tick: 109}
  task_97: {agent: agent_0, tick: 356}
  task_98: {agent: agent_5, tick: 312}
  task_99: {agent: agent_8, tick: 140}
wall_time_s: 0.115657359
