mission: problem_2
approach: glocal
seed: 122029
makespan_ticks: 754
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 237, repaired_by: agents, cause: injected, kind: partial, capability: camera}
  - {agent: agent_5, tick: 415, repaired_by: agents, cause: injected, kind: partial, capability: gripper}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 554}
  task_1: {agent: agent_1, tick: 44}
  task_2: {agent: agent_3, tick: 470}
  task_3: {agent: agent_6, tick: 526}
  task_4: {agent: agent_7, tick: 29}
  task_5: {agent: agent_3, tick: 222}
  task_6: {agent: agent_7, tick: 90}
  task_7: {agent: agent_8, tick: 454}
  task_8: {agent: agent_9, tick: 753}
  task_9: {agent: agent_7, tick: 383}
  task_10: {agent: agent_1, tick: 128}
  task_11: {agent: agent_3, tick: 391}
  task_12: {agent: agent_6, tick: 313}
  task_13: {agent: agent_9, tick: 448}
  task_14: {agent: agent_4, tick: 59}
  task_15: {agent: agent_4, tick: 496}
  task_16: {agent: agent_8, tick: 307}
  task_17: {agent: agent_1, tick: 411}
  task_18: {agent: agent_3, tick: 541}
  task_19: {agent: agent_4, tick: 328}
  task_20: {agent: agent_0, tick: 79}
  task_21: {agent: agent_5, tick: 349}
  task_22: {agent: agent_3, tick: 630}
  task_23: {agent: agent_1, tick: 561}
  task_24: {agent: agent_7, tick: 562}
  task_25: {agent: agent_5, tick: 133}
  task_26: {agent: agent_9, tick: 39}
  task_27: {agent: agent_5, tick: 104}
  task_28: {agent: agent_6, tick: 476}
  task_29: {agent: agent_6, tick: 139}
  task_30: {agent: agent_6, tick: 644}
  task_31: {agent: agent_1, tick: 484}
  task_32: {agent: agent_4, tick: 448}
  task_33: {agent: agent_6, tick: 404}
  task_34: {agent: agent_3, tick: 166}
  task_35: {agent: agent_3, tick: 287}
  task_36: {agent: agent_3, tick: 571}
  task_37: {agent: agent_6, tick: 344}
  task_38: {agent: agent_4, tick: 99}
  task_39: {agent: agent_2, tick: 334}
  task_40: {agent: agent_2, tick: 555}
  task_41: {agent: agent_1, tick: 350}
  task_42: {agent: agent_4, tick: 564}
  task_43: {agent: agent_1, tick: 281}
  task_44: {agent: agent_8, tick: 190}
  task_45: {agent: agent_6, tick: 71}
  task_46: {agent: agent_5, tick: 398}
  task_47: {agent: agent_9, tick: 113}
  task_48: {agent: agent_9, tick: 467}
  task_49: {agent: agent_5, tick: 202}
  task_50: {agent: agent_5, tick: 236}
  task_51: {agent: agent_6, tick: 580}
  task_52: {agent: agent_6, tick: 561}
  task_53: {agent: agent_9, tick: 321}
  task_54: {agent: agent_9, tick: 149}
  task_55: {agent: agent_5, tick: 463}
  task_56: {agent: agent_3, tick: 438}
  task_57: {agent: agent_2, tick: 457}
  task_58: {agent: agent_8, tick: 137}
  task_59: {agent: agent_2, tick: 522}
  task_60: {agent: agent_9, tick: 238}
  task_61: {agent: agent_9, tick: 698}
  task_62: {agent: agent_7, tick: 211}
  task_63: {agent: agent_7, tick: 319}
  task_64: {agent: agent_3, tick: 78}
  task_65: {agent: agent_4, tick: 258}
  task_66: {agent: agent_1, tick: 325}
  task_67: {agent: agent_7, tick: 244}
  task_68: {agent: agent_9, tick: 279}
  task_69: {agent: agent_4, tick: 366}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_4, tick: 439}
  task_72: {agent: agent_1, tick: 217}
  task_73: {agent: agent_0, tick: 166}
  task_74: {agent: agent_3, tick: 339}
  task_75: {agent: agent_3, tick: 264}
  task_76: {agent: agent_5, tick: 66}
  task_77: {agent: agent_6, tick: 263}
  task_78: {agent: agent_2, tick: 413}
  task_79: {agent: agent_5, tick: 496}
  task_80: {agent: agent_4, tick: 200}
  task_81: {agent: agent_4, tick: 220}
  task_82: {agent: agent_4, tick: 610}
  task_83: {agent: agent_9, tick: 578}
  task_84: {agent: agent_2, tick: 156}
  task_85: {agent: agent_9, tick: 396}
  task_86: {agent: agent_8, tick: 421}
  task_87: {agent: agent_7, tick: 145}
  task_88: {agent: agent_2, tick: 238}
  task_89: {agent: agent_6, tick: 188}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 540}
  task_92: {agent: agent_9, tick: 627}
  task_93: {agent: agent_5, tick: 281}
  task_94: {agent: agent_3, tick: 120}
  task_95: {agent: agent_8, tick: 32}
  task_96: {agent: agent_8, tick: 231}
  task_97: {agent: agent_7, tick: 477}
  task_98: {agent: agent_8, tick: 520}
  task_99: {agent: agent_8, tick: 389}
wall_time_s: 0.119091764
