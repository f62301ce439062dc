mission: problem_2
approach: glocal
seed: 122001
makespan_ticks: 843
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 256, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 503, repaired_by: agents, cause: injected, kind: partial, capability: gripper}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 626}
  task_1: {agent: agent_1, tick: 415}
  task_2: {agent: agent_6, tick: 356}
  task_3: {agent: agent_2, tick: 341}
  task_4: {agent: agent_7, tick: 419}
  task_5: {agent: agent_2, tick: 487}
  task_6: {agent: agent_7, tick: 480}
  task_7: {agent: agent_1, tick: 195}
  task_8: {agent: agent_0, tick: 592}
  task_9: {agent: agent_7, tick: 317}
  task_10: {agent: agent_0, tick: 540}
  task_11: {agent: agent_5, tick: 334}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_9, tick: 588}
  task_14: {agent: agent_2, tick: 132}
  task_15: {agent: agent_3, tick: 399}
  task_16: {agent: agent_4, tick: 519}
  task_17: {agent: agent_7, tick: 407}
  task_18: {agent: agent_0, tick: 343}
  task_19: {agent: agent_4, tick: 244}
  task_20: {agent: agent_8, tick: 357}
  task_21: {agent: agent_5, tick: 464}
  task_22: {agent: agent_0, tick: 210}
  task_23: {agent: agent_0, tick: 272}
  task_24: {agent: agent_1, tick: 518}
  task_25: {agent: agent_3, tick: 126}
  task_26: {agent: agent_9, tick: 240}
  task_27: {agent: agent_5, tick: 541}
  task_28: {agent: agent_4, tick: 89}
  task_29: {agent: agent_9, tick: 413}
  task_30: {agent: agent_5, tick: 494}
  task_31: {agent: agent_7, tick: 228}
  task_32: {agent: agent_5, tick: 555}
  task_33: {agent: agent_2, tick: 261}
  task_34: {agent: agent_5, tick: 195}
  task_35: {agent: agent_5, tick: 42}
  task_36: {agent: agent_5, tick: 227}
  task_37: {agent: agent_9, tick: 327}
  task_38: {agent: agent_4, tick: 131}
  task_39: {agent: agent_4, tick: 810}
  task_40: {agent: agent_2, tick: 296}
  task_41: {agent: agent_1, tick: 219}
  task_42: {agent: agent_6, tick: 161}
  task_43: {agent: agent_7, tick: 124}
  task_44: {agent: agent_4, tick: 842}
  task_45: {agent: agent_3, tick: 593}
  task_46: {agent: agent_1, tick: 299}
  task_47: {agent: agent_9, tick: 152}
  task_48: {agent: agent_6, tick: 297}
  task_49: {agent: agent_3, tick: 308}
  task_50: {agent: agent_3, tick: 342}
  task_51: {agent: agent_8, tick: 270}
  task_52: {agent: agent_8, tick: 180}
  task_53: {agent: agent_0, tick: 369}
  task_54: {agent: agent_9, tick: 188}
  task_55: {agent: agent_4, tick: 727}
  task_56: {agent: agent_5, tick: 283}
  task_57: {agent: agent_6, tick: 590}
  task_58: {agent: agent_8, tick: 235}
  task_59: {agent: agent_2, tick: 589}
  task_60: {agent: agent_0, tick: 119}
  task_61: {agent: agent_3, tick: 250}
  task_62: {agent: agent_7, tick: 48}
  task_63: {agent: agent_7, tick: 565}
  task_64: {agent: agent_5, tick: 91}
  task_65: {agent: agent_3, tick: 646}
  task_66: {agent: agent_9, tick: 442}
  task_67: {agent: agent_1, tick: 142}
  task_68: {agent: agent_1, tick: 589}
  task_69: {agent: agent_4, tick: 464}
  task_70: {agent: agent_4, tick: 158}
  task_71: {agent: agent_0, tick: 468}
  task_72: {agent: agent_0, tick: 44}
  task_73: {agent: agent_9, tick: 298}
  task_74: {agent: agent_5, tick: 145}
  task_75: {agent: agent_5, tick: 384}
  task_76: {agent: agent_3, tick: 64}
  task_77: {agent: agent_2, tick: 197}
  task_78: {agent: agent_6, tick: 546}
  task_79: {agent: agent_4, tick: 660}
  task_80: {agent: agent_4, tick: 332}
  task_81: {agent: agent_8, tick: 94}
  task_82: {agent: agent_2, tick: 59}
  task_83: {agent: agent_6, tick: 229}
  task_84: {agent: agent_4, tick: 606}
  task_85: {agent: agent_6, tick: 422}
  task_86: {agent: agent_3, tick: 541}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_6, tick: 50}
  task_89: {agent: agent_4, tick: 436}
  task_90: {agent: agent_3, tick: 196}
  task_91: {agent: agent_9, tick: 549}
  task_92: {agent: agent_6, tick: 205}
  task_93: {agent: agent_6, tick: 286}
  task_94: {agent: agent_2, tick: 425}
  task_95: {agent: agent_4, tick: 370}
  task_96: {agent: agent_9, tick: 85}
  task_97: {agent: agent_1, tick: 354}
  task_98: {agent: agent_8, tick: 55}
  task_99: {agent: agent_3, tick: 508}
wall_time_s: 0.124494004
