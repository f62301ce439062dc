mission: problem_2
approach: adaptive
seed: 122015
makespan_ticks: 676
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 398, repaired_by: agents, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_0, tick: 447, repaired_by: agents, cause: injected, kind: partial, capability: lidar}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_4, tick: 581}
  task_1: {agent: agent_9, tick: 468}
  task_2: {agent: agent_5, tick: 470}
  task_3: {agent: agent_4, tick: 302}
  task_4: {agent: agent_1, tick: 129}
  task_5: {agent: agent_5, tick: 584}
  task_6: {agent: agent_7, tick: 385}
  task_7: {agent: agent_0, tick: 25}
  task_8: {agent: agent_9, tick: 562}
  task_9: {agent: agent_7, tick: 287}
  task_10: {agent: agent_7, tick: 238}
  task_11: {agent: agent_8, tick: 382}
  task_12: {agent: agent_6, tick: 556}
  task_13: {agent: agent_9, tick: 390}
  task_14: {agent: agent_4, tick: 336}
  task_15: {agent: agent_4, tick: 197}
  task_16: {agent: agent_8, tick: 483}
  task_17: {agent: agent_1, tick: 117}
  task_18: {agent: agent_0, tick: 320}
  task_19: {agent: agent_3, tick: 447}
  task_20: {agent: agent_0, tick: 105}
  task_21: {agent: agent_5, tick: 427}
  task_22: {agent: agent_0, tick: 256}
  task_23: {agent: agent_1, tick: 313}
  task_24: {agent: agent_7, tick: 481}
  task_25: {agent: agent_6, tick: 242}
  task_26: {agent: agent_6, tick: 600}
  task_27: {agent: agent_4, tick: 216}
  task_28: {agent: agent_2, tick: 157}
  task_29: {agent: agent_0, tick: 444}
  task_30: {agent: agent_4, tick: 49}
  task_31: {agent: agent_9, tick: 420}
  task_32: {agent: agent_4, tick: 231}
  task_33: {agent: agent_2, tick: 631}
  task_34: {agent: agent_5, tick: 528}
  task_35: {agent: agent_5, tick: 269}
  task_36: {agent: agent_5, tick: 317}
  task_37: {agent: agent_6, tick: 627}
  task_38: {agent: agent_3, tick: 503}
  task_39: {agent: agent_2, tick: 222}
  task_40: {agent: agent_3, tick: 37}
  task_41: {agent: agent_1, tick: 173}
  task_42: {agent: agent_6, tick: 166}
  task_43: {agent: agent_7, tick: 630}
  task_44: {agent: agent_3, tick: 618}
  task_45: {agent: agent_8, tick: 156}
  task_46: {agent: agent_1, tick: 364}
  task_47: {agent: agent_6, tick: 506}
  task_48: {agent: agent_9, tick: 146}
  task_49: {agent: agent_4, tick: 134}
  task_50: {agent: agent_5, tick: 197}
  task_51: {agent: agent_0, tick: 163}
  task_52: {agent: agent_8, tick: 520}
  task_53: {agent: agent_9, tick: 283}
  task_54: {agent: agent_1, tick: 443}
  task_55: {agent: agent_8, tick: 580}
  task_56: {agent: agent_5, tick: 372}
  task_57: {agent: agent_2, tick: 346}
  task_58: {agent: agent_3, tick: 92}
  task_59: {agent: agent_2, tick: 567}
  task_60: {agent: agent_9, tick: 349}
  task_61: {agent: agent_0, tick: 561}
  task_62: {agent: agent_7, tick: 48}
  task_63: {agent: agent_9, tick: 628}
  task_64: {agent: agent_2, tick: 466}
  task_65: {agent: agent_4, tick: 543}
  task_66: {agent: agent_7, tick: 572}
  task_67: {agent: agent_9, tick: 675}
  task_68: {agent: agent_1, tick: 54}
  task_69: {agent: agent_5, tick: 40}
  task_70: {agent: agent_6, tick: 433}
  task_71: {agent: agent_9, tick: 113}
  task_72: {agent: agent_0, tick: 124}
  task_73: {agent: agent_8, tick: 258}
  task_74: {agent: agent_3, tick: 173}
  task_75: {agent: agent_5, tick: 626}
  task_76: {agent: agent_3, tick: 354}
  task_77: {agent: agent_3, tick: 565}
  task_78: {agent: agent_2, tick: 301}
  task_79: {agent: agent_8, tick: 294}
  task_80: {agent: agent_8, tick: 78}
  task_81: {agent: agent_4, tick: 504}
  task_82: {agent: agent_2, tick: 59}
  task_83: {agent: agent_0, tick: 482}
  task_84: {agent: agent_6, tick: 317}
  task_85: {agent: agent_9, tick: 251}
  task_86: {agent: agent_4, tick: 390}
  task_87: {agent: agent_7, tick: 135}
  task_88: {agent: agent_6, tick: 399}
  task_89: {agent: agent_6, tick: 71}
  task_90: {agent: agent_5, tick: 155}
  task_91: {agent: agent_3, tick: 293}
  task_92: {agent: agent_6, tick: 211}
  task_93: {agent: agent_3, tick: 226}
  task_94: {agent: agent_2, tick: 422}
  task_95: {agent: agent_4, tick: 476}
  task_96: {agent: agent_1, tick: 498}
  task_97: {agent: agent_1, tick: 597}
  task_98: {agent: agent_4, tick: 630}
  task_99: {agent: agent_4, tick: 449}
wall_time_s: 0.116972516
