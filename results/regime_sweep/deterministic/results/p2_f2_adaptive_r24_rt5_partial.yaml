mission: problem_2
approach: adaptive
seed: 122024
makespan_ticks: 674
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 456, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_6, tick: 557, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_4, tick: 270}
  task_1: {agent: agent_9, tick: 267}
  task_2: {agent: agent_5, tick: 642}
  task_3: {agent: agent_6, tick: 66}
  task_4: {agent: agent_9, tick: 546}
  task_5: {agent: agent_5, tick: 166}
  task_6: {agent: agent_1, tick: 609}
  task_7: {agent: agent_0, tick: 25}
  task_8: {agent: agent_9, tick: 361}
  task_9: {agent: agent_7, tick: 594}
  task_10: {agent: agent_7, tick: 539}
  task_11: {agent: agent_8, tick: 407}
  task_12: {agent: agent_0, tick: 387}
  task_13: {agent: agent_8, tick: 438}
  task_14: {agent: agent_4, tick: 124}
  task_15: {agent: agent_3, tick: 668}
  task_16: {agent: agent_4, tick: 93}
  task_17: {agent: agent_5, tick: 431}
  task_18: {agent: agent_9, tick: 207}
  task_19: {agent: agent_3, tick: 198}
  task_20: {agent: agent_0, tick: 615}
  task_21: {agent: agent_8, tick: 505}
  task_22: {agent: agent_3, tick: 540}
  task_23: {agent: agent_7, tick: 253}
  task_24: {agent: agent_1, tick: 131}
  task_25: {agent: agent_5, tick: 504}
  task_26: {agent: agent_0, tick: 343}
  task_27: {agent: agent_5, tick: 476}
  task_28: {agent: agent_6, tick: 513}
  task_29: {agent: agent_0, tick: 673}
  task_30: {agent: agent_6, tick: 164}
  task_31: {agent: agent_7, tick: 176}
  task_32: {agent: agent_3, tick: 620}
  task_33: {agent: agent_2, tick: 418}
  task_34: {agent: agent_5, tick: 111}
  task_35: {agent: agent_3, tick: 385}
  task_36: {agent: agent_5, tick: 200}
  task_37: {agent: agent_0, tick: 501}
  task_38: {agent: agent_2, tick: 554}
  task_39: {agent: agent_6, tick: 427}
  task_40: {agent: agent_3, tick: 96}
  task_41: {agent: agent_7, tick: 28}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_1, tick: 264}
  task_44: {agent: agent_8, tick: 119}
  task_45: {agent: agent_4, tick: 641}
  task_46: {agent: agent_7, tick: 136}
  task_47: {agent: agent_0, tick: 452}
  task_48: {agent: agent_6, tick: 177}
  task_49: {agent: agent_8, tick: 623}
  task_50: {agent: agent_8, tick: 657}
  task_51: {agent: agent_3, tick: 351}
  task_52: {agent: agent_8, tick: 176}
  task_53: {agent: agent_9, tick: 66}
  task_54: {agent: agent_1, tick: 199}
  task_55: {agent: agent_8, tick: 235}
  task_56: {agent: agent_5, tick: 609}
  task_57: {agent: agent_2, tick: 485}
  task_58: {agent: agent_3, tick: 62}
  task_59: {agent: agent_6, tick: 294}
  task_60: {agent: agent_8, tick: 291}
  task_61: {agent: agent_9, tick: 412}
  task_62: {agent: agent_7, tick: 431}
  task_63: {agent: agent_0, tick: 125}
  task_64: {agent: agent_5, tick: 255}
  task_65: {agent: agent_4, tick: 232}
  task_66: {agent: agent_7, tick: 63}
  task_67: {agent: agent_7, tick: 394}
  task_68: {agent: agent_1, tick: 358}
  task_69: {agent: agent_3, tick: 312}
  task_70: {agent: agent_6, tick: 536}
  task_71: {agent: agent_0, tick: 185}
  task_72: {agent: agent_7, tick: 330}
  task_73: {agent: agent_0, tick: 303}
  task_74: {agent: agent_8, tick: 355}
  task_75: {agent: agent_5, tick: 62}
  task_76: {agent: agent_5, tick: 333}
  task_77: {agent: agent_2, tick: 619}
  task_78: {agent: agent_6, tick: 375}
  task_79: {agent: agent_4, tick: 42}
  task_80: {agent: agent_4, tick: 546}
  task_81: {agent: agent_4, tick: 301}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_9, tick: 519}
  task_84: {agent: agent_2, tick: 187}
  task_85: {agent: agent_9, tick: 141}
  task_86: {agent: agent_4, tick: 412}
  task_87: {agent: agent_5, tick: 386}
  task_88: {agent: agent_6, tick: 612}
  task_89: {agent: agent_4, tick: 181}
  task_90: {agent: agent_2, tick: 281}
  task_91: {agent: agent_9, tick: 629}
  task_92: {agent: agent_9, tick: 495}
  task_93: {agent: agent_6, tick: 134}
  task_94: {agent: agent_3, tick: 429}
  task_95: {agent: agent_8, tick: 32}
  task_96: {agent: agent_1, tick: 495}
  task_97: {agent: agent_1, tick: 46}
  task_98: {agent: agent_3, tick: 258}
  task_99: {agent: agent_4, tick: 379}
wall_time_s: 0.308292939
