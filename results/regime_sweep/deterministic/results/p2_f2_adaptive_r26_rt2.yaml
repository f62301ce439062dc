mission: problem_2
approach: adaptive
seed: 122026
makespan_ticks: 949
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 181, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_4, tick: 445, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 899}
  task_1: {agent: agent_7, tick: 205}
  task_2: {agent: agent_3, tick: 135}
  task_3: {agent: agent_5, tick: 272}
  task_4: {agent: agent_7, tick: 417}
  task_5: {agent: agent_6, tick: 740}
  task_6: {agent: agent_9, tick: 97}
  task_7: {agent: agent_9, tick: 553}
  task_8: {agent: agent_8, tick: 153}
  task_9: {agent: agent_1, tick: 903}
  task_10: {agent: agent_0, tick: 568}
  task_11: {agent: agent_5, tick: 757}
  task_12: {agent: agent_0, tick: 143}
  task_13: {agent: agent_9, tick: 296}
  task_14: {agent: agent_5, tick: 306}
  task_15: {agent: agent_3, tick: 639}
  task_16: {agent: agent_5, tick: 349}
  task_17: {agent: agent_1, tick: 385}
  task_18: {agent: agent_9, tick: 798}
  task_19: {agent: agent_3, tick: 732}
  task_20: {agent: agent_0, tick: 341}
  task_21: {agent: agent_3, tick: 265}
  task_22: {agent: agent_9, tick: 734}
  task_23: {agent: agent_1, tick: 72}
  task_24: {agent: agent_1, tick: 296}
  task_25: {agent: agent_6, tick: 306}
  task_26: {agent: agent_0, tick: 252}
  task_27: {agent: agent_3, tick: 596}
  task_28: {agent: agent_6, tick: 72}
  task_29: {agent: agent_0, tick: 64}
  task_30: {agent: agent_3, tick: 207}
  task_31: {agent: agent_0, tick: 426}
  task_32: {agent: agent_3, tick: 581}
  task_33: {agent: agent_2, tick: 288}
  task_34: {agent: agent_3, tick: 101}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_3, tick: 322}
  task_37: {agent: agent_0, tick: 211}
  task_38: {agent: agent_5, tick: 390}
  task_39: {agent: agent_2, tick: 348}
  task_40: {agent: agent_6, tick: 815}
  task_41: {agent: agent_1, tick: 797}
  task_42: {agent: agent_5, tick: 165}
  task_43: {agent: agent_1, tick: 578}
  task_44: {agent: agent_3, tick: 417}
  task_45: {agent: agent_0, tick: 900}
  task_46: {agent: agent_9, tick: 336}
  task_47: {agent: agent_6, tick: 139}
  task_48: {agent: agent_6, tick: 415}
  task_49: {agent: agent_5, tick: 938}
  task_50: {agent: agent_5, tick: 877}
  task_51: {agent: agent_9, tick: 364}
  task_52: {agent: agent_9, tick: 391}
  task_53: {agent: agent_0, tick: 769}
  task_54: {agent: agent_1, tick: 158}
  task_55: {agent: agent_5, tick: 686}
  task_56: {agent: agent_5, tick: 804}
  task_57: {agent: agent_2, tick: 784}
  task_58: {agent: agent_3, tick: 504}
  task_59: {agent: agent_6, tick: 536}
  task_60: {agent: agent_9, tick: 945}
  task_61: {agent: agent_6, tick: 367}
  task_62: {agent: agent_7, tick: 91}
  task_63: {agent: agent_9, tick: 226}
  task_64: {agent: agent_2, tick: 715}
  task_65: {agent: agent_2, tick: 595}
  task_66: {agent: agent_9, tick: 521}
  task_67: {agent: agent_7, tick: 54}
  task_68: {agent: agent_7, tick: 246}
  task_69: {agent: agent_5, tick: 229}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 163}
  task_72: {agent: agent_0, tick: 657}
  task_73: {agent: agent_6, tick: 596}
  task_74: {agent: agent_4, tick: 187}
  task_75: {agent: agent_4, tick: 226}
  task_76: {agent: agent_4, tick: 309}
  task_77: {agent: agent_2, tick: 524}
  task_78: {agent: agent_2, tick: 428}
  task_79: {agent: agent_3, tick: 531}
  task_80: {agent: agent_5, tick: 556}
  task_81: {agent: agent_0, tick: 941}
  task_82: {agent: agent_2, tick: 142}
  task_83: {agent: agent_9, tick: 602}
  task_84: {agent: agent_5, tick: 92}
  task_85: {agent: agent_9, tick: 861}
  task_86: {agent: agent_3, tick: 783}
  task_87: {agent: agent_0, tick: 712}
  task_88: {agent: agent_4, tick: 401}
  task_89: {agent: agent_2, tick: 872}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_4, tick: 108}
  task_92: {agent: agent_8, tick: 74}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_6, tick: 678}
  task_95: {agent: agent_5, tick: 481}
  task_96: {agent: agent_7, tick: 348}
  task_97: {agent: agent_1, tick: 691}
  task_98: {agent: agent_3, tick: 948}
  task_99: {agent: agent_3, tick: 842}
wall_time_s: 0.398310919
