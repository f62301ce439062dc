mission: problem_2
approach: planner
seed: 122001
makespan_ticks: 890
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 256, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_5, tick: 469, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_4, tick: 806}
  task_1: {agent: agent_9, tick: 877}
  task_2: {agent: agent_2, tick: 559}
  task_3: {agent: agent_2, tick: 865}
  task_4: {agent: agent_9, tick: 841}
  task_5: {agent: agent_2, tick: 630}
  task_6: {agent: agent_7, tick: 781}
  task_7: {agent: agent_1, tick: 195}
  task_8: {agent: agent_0, tick: 577}
  task_9: {agent: agent_7, tick: 623}
  task_10: {agent: agent_7, tick: 675}
  task_11: {agent: agent_5, tick: 400}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_6, tick: 826}
  task_14: {agent: agent_2, tick: 132}
  task_15: {agent: agent_3, tick: 685}
  task_16: {agent: agent_3, tick: 797}
  task_17: {agent: agent_7, tick: 888}
  task_18: {agent: agent_0, tick: 879}
  task_19: {agent: agent_4, tick: 244}
  task_20: {agent: agent_9, tick: 809}
  task_21: {agent: agent_3, tick: 573}
  task_22: {agent: agent_0, tick: 210}
  task_23: {agent: agent_0, tick: 743}
  task_24: {agent: agent_1, tick: 413}
  task_25: {agent: agent_3, tick: 126}
  task_26: {agent: agent_9, tick: 240}
  task_27: {agent: agent_3, tick: 642}
  task_28: {agent: agent_4, tick: 89}
  task_29: {agent: agent_9, tick: 740}
  task_30: {agent: agent_6, tick: 352}
  task_31: {agent: agent_7, tick: 228}
  task_32: {agent: agent_3, tick: 627}
  task_33: {agent: agent_4, tick: 630}
  task_34: {agent: agent_5, tick: 195}
  task_35: {agent: agent_5, tick: 42}
  task_36: {agent: agent_5, tick: 227}
  task_37: {agent: agent_6, tick: 736}
  task_38: {agent: agent_4, tick: 131}
  task_39: {agent: agent_4, tick: 463}
  task_40: {agent: agent_2, tick: 418}
  task_41: {agent: agent_1, tick: 219}
  task_42: {agent: agent_6, tick: 161}
  task_43: {agent: agent_7, tick: 124}
  task_44: {agent: agent_4, tick: 552}
  task_45: {agent: agent_9, tick: 672}
  task_46: {agent: agent_0, tick: 659}
  task_47: {agent: agent_9, tick: 152}
  task_48: {agent: agent_3, tick: 431}
  task_49: {agent: agent_3, tick: 366}
  task_50: {agent: agent_3, tick: 400}
  task_51: {agent: agent_6, tick: 772}
  task_52: {agent: agent_8, tick: 180}
  task_53: {agent: agent_9, tick: 370}
  task_54: {agent: agent_9, tick: 188}
  task_55: {agent: agent_3, tick: 889}
  task_56: {agent: agent_5, tick: 349}
  task_57: {agent: agent_6, tick: 650}
  task_58: {agent: agent_8, tick: 235}
  task_59: {agent: agent_2, tick: 385}
  task_60: {agent: agent_0, tick: 119}
  task_61: {agent: agent_3, tick: 250}
  task_62: {agent: agent_7, tick: 48}
  task_63: {agent: agent_7, tick: 403}
  task_64: {agent: agent_5, tick: 91}
  task_65: {agent: agent_4, tick: 768}
  task_66: {agent: agent_9, tick: 602}
  task_67: {agent: agent_1, tick: 142}
  task_68: {agent: agent_7, tick: 825}
  task_69: {agent: agent_3, tick: 742}
  task_70: {agent: agent_4, tick: 158}
  task_71: {agent: agent_0, tick: 424}
  task_72: {agent: agent_0, tick: 44}
  task_73: {agent: agent_6, tick: 707}
  task_74: {agent: agent_5, tick: 145}
  task_75: {agent: agent_5, tick: 450}
  task_76: {agent: agent_3, tick: 64}
  task_77: {agent: agent_2, tick: 197}
  task_78: {agent: agent_2, tick: 792}
  task_79: {agent: agent_3, tick: 822}
  task_80: {agent: agent_4, tick: 887}
  task_81: {agent: agent_8, tick: 94}
  task_82: {agent: agent_2, tick: 59}
  task_83: {agent: agent_6, tick: 229}
  task_84: {agent: agent_6, tick: 452}
  task_85: {agent: agent_0, tick: 813}
  task_86: {agent: agent_4, tick: 383}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_6, tick: 50}
  task_89: {agent: agent_6, tick: 581}
  task_90: {agent: agent_3, tick: 196}
  task_91: {agent: agent_9, tick: 469}
  task_92: {agent: agent_6, tick: 205}
  task_93: {agent: agent_6, tick: 864}
  task_94: {agent: agent_2, tick: 679}
  task_95: {agent: agent_4, tick: 342}
  task_96: {agent: agent_9, tick: 85}
  task_97: {agent: agent_1, tick: 627}
  task_98: {agent: agent_8, tick: 55}
  task_99: {agent: agent_4, tick: 723}
wall_time_s: 0.324396825
