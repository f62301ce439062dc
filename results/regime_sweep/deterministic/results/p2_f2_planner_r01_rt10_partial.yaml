mission: problem_2
approach: planner
seed: 122001
makespan_ticks: 764
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 256, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 498, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_4, tick: 341}
  task_1: {agent: agent_7, tick: 459}
  task_2: {agent: agent_5, tick: 332}
  task_3: {agent: agent_2, tick: 647}
  task_4: {agent: agent_8, tick: 304}
  task_5: {agent: agent_2, tick: 414}
  task_6: {agent: agent_1, tick: 372}
  task_7: {agent: agent_1, tick: 195}
  task_8: {agent: agent_8, tick: 485}
  task_9: {agent: agent_1, tick: 734}
  task_10: {agent: agent_7, tick: 716}
  task_11: {agent: agent_3, tick: 393}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_9, tick: 712}
  task_14: {agent: agent_2, tick: 132}
  task_15: {agent: agent_3, tick: 648}
  task_16: {agent: agent_4, tick: 667}
  task_17: {agent: agent_1, tick: 423}
  task_18: {agent: agent_0, tick: 336}
  task_19: {agent: agent_4, tick: 244}
  task_20: {agent: agent_9, tick: 355}
  task_21: {agent: agent_3, tick: 456}
  task_22: {agent: agent_0, tick: 210}
  task_23: {agent: agent_7, tick: 398}
  task_24: {agent: agent_1, tick: 618}
  task_25: {agent: agent_3, tick: 126}
  task_26: {agent: agent_9, tick: 240}
  task_27: {agent: agent_4, tick: 569}
  task_28: {agent: agent_4, tick: 89}
  task_29: {agent: agent_8, tick: 369}
  task_30: {agent: agent_2, tick: 724}
  task_31: {agent: agent_7, tick: 228}
  task_32: {agent: agent_4, tick: 583}
  task_33: {agent: agent_5, tick: 740}
  task_34: {agent: agent_5, tick: 195}
  task_35: {agent: agent_5, tick: 42}
  task_36: {agent: agent_5, tick: 227}
  task_37: {agent: agent_9, tick: 492}
  task_38: {agent: agent_4, tick: 131}
  task_39: {agent: agent_5, tick: 658}
  task_40: {agent: agent_6, tick: 563}
  task_41: {agent: agent_1, tick: 219}
  task_42: {agent: agent_6, tick: 161}
  task_43: {agent: agent_7, tick: 124}
  task_44: {agent: agent_4, tick: 730}
  task_45: {agent: agent_9, tick: 428}
  task_46: {agent: agent_1, tick: 307}
  task_47: {agent: agent_9, tick: 152}
  task_48: {agent: agent_3, tick: 479}
  task_49: {agent: agent_3, tick: 585}
  task_50: {agent: agent_3, tick: 300}
  task_51: {agent: agent_9, tick: 658}
  task_52: {agent: agent_8, tick: 180}
  task_53: {agent: agent_9, tick: 752}
  task_54: {agent: agent_9, tick: 188}
  task_55: {agent: agent_5, tick: 461}
  task_56: {agent: agent_5, tick: 299}
  task_57: {agent: agent_6, tick: 378}
  task_58: {agent: agent_8, tick: 235}
  task_59: {agent: agent_6, tick: 442}
  task_60: {agent: agent_0, tick: 119}
  task_61: {agent: agent_3, tick: 250}
  task_62: {agent: agent_7, tick: 48}
  task_63: {agent: agent_0, tick: 462}
  task_64: {agent: agent_5, tick: 91}
  task_65: {agent: agent_6, tick: 645}
  task_66: {agent: agent_7, tick: 606}
  task_67: {agent: agent_1, tick: 142}
  task_68: {agent: agent_1, tick: 483}
  task_69: {agent: agent_4, tick: 524}
  task_70: {agent: agent_4, tick: 158}
  task_71: {agent: agent_8, tick: 753}
  task_72: {agent: agent_0, tick: 44}
  task_73: {agent: agent_8, tick: 645}
  task_74: {agent: agent_5, tick: 145}
  task_75: {agent: agent_5, tick: 394}
  task_76: {agent: agent_3, tick: 64}
  task_77: {agent: agent_2, tick: 197}
  task_78: {agent: agent_5, tick: 606}
  task_79: {agent: agent_5, tick: 494}
  task_80: {agent: agent_3, tick: 763}
  task_81: {agent: agent_8, tick: 94}
  task_82: {agent: agent_2, tick: 59}
  task_83: {agent: agent_6, tick: 229}
  task_84: {agent: agent_2, tick: 583}
  task_85: {agent: agent_0, tick: 635}
  task_86: {agent: agent_4, tick: 405}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_6, tick: 50}
  task_89: {agent: agent_6, tick: 714}
  task_90: {agent: agent_3, tick: 196}
  task_91: {agent: agent_9, tick: 615}
  task_92: {agent: agent_6, tick: 205}
  task_93: {agent: agent_6, tick: 294}
  task_94: {agent: agent_2, tick: 352}
  task_95: {agent: agent_4, tick: 292}
  task_96: {agent: agent_9, tick: 85}
  task_97: {agent: agent_7, tick: 334}
  task_98: {agent: agent_8, tick: 55}
  task_99: {agent: agent_4, tick: 463}
wall_time_s: 0.314339793
