mission: problem_2
approach: planner
seed: 122021
makespan_ticks: 1018
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 160, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 681, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 89}
  task_1: {agent: agent_1, tick: 670}
  task_2: {agent: agent_4, tick: 622}
  task_3: {agent: agent_6, tick: 66}
  task_4: {agent: agent_9, tick: 910}
  task_5: {agent: agent_2, tick: 628}
  task_6: {agent: agent_7, tick: 81}
  task_7: {agent: agent_9, tick: 131}
  task_8: {agent: agent_0, tick: 134}
  task_9: {agent: agent_0, tick: 313}
  task_10: {agent: agent_1, tick: 851}
  task_11: {agent: agent_4, tick: 589}
  task_12: {agent: agent_4, tick: 1010}
  task_13: {agent: agent_9, tick: 427}
  task_14: {agent: agent_6, tick: 400}
  task_15: {agent: agent_4, tick: 362}
  task_16: {agent: agent_8, tick: 907}
  task_17: {agent: agent_9, tick: 545}
  task_18: {agent: agent_0, tick: 668}
  task_19: {agent: agent_5, tick: 863}
  task_20: {agent: agent_9, tick: 88}
  task_21: {agent: agent_8, tick: 456}
  task_22: {agent: agent_8, tick: 561}
  task_23: {agent: agent_1, tick: 505}
  task_24: {agent: agent_1, tick: 72}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_3, tick: 157}
  task_27: {agent: agent_4, tick: 87}
  task_28: {agent: agent_2, tick: 945}
  task_29: {agent: agent_6, tick: 461}
  task_30: {agent: agent_2, tick: 495}
  task_31: {agent: agent_8, tick: 488}
  task_32: {agent: agent_4, tick: 72}
  task_33: {agent: agent_2, tick: 833}
  task_34: {agent: agent_4, tick: 818}
  task_35: {agent: agent_5, tick: 527}
  task_36: {agent: agent_4, tick: 665}
  task_37: {agent: agent_6, tick: 914}
  task_38: {agent: agent_2, tick: 986}
  task_39: {agent: agent_6, tick: 620}
  task_40: {agent: agent_3, tick: 51}
  task_41: {agent: agent_9, tick: 288}
  task_42: {agent: agent_2, tick: 365}
  task_43: {agent: agent_7, tick: 391}
  task_44: {agent: agent_4, tick: 962}
  task_45: {agent: agent_8, tick: 1015}
  task_46: {agent: agent_7, tick: 288}
  task_47: {agent: agent_6, tick: 988}
  task_48: {agent: agent_8, tick: 393}
  task_49: {agent: agent_4, tick: 443}
  task_50: {agent: agent_8, tick: 805}
  task_51: {agent: agent_0, tick: 501}
  task_52: {agent: agent_6, tick: 100}
  task_53: {agent: agent_8, tick: 587}
  task_54: {agent: agent_7, tick: 438}
  task_55: {agent: agent_5, tick: 496}
  task_56: {agent: agent_4, tick: 538}
  task_57: {agent: agent_6, tick: 882}
  task_58: {agent: agent_3, tick: 106}
  task_59: {agent: agent_5, tick: 1017}
  task_60: {agent: agent_6, tick: 337}
  task_61: {agent: agent_9, tick: 1006}
  task_62: {agent: agent_1, tick: 353}
  task_63: {agent: agent_7, tick: 1003}
  task_64: {agent: agent_5, tick: 623}
  task_65: {agent: agent_5, tick: 318}
  task_66: {agent: agent_1, tick: 608}
  task_67: {agent: agent_7, tick: 928}
  task_68: {agent: agent_0, tick: 389}
  task_69: {agent: agent_8, tick: 341}
  task_70: {agent: agent_2, tick: 1014}
  task_71: {agent: agent_9, tick: 372}
  task_72: {agent: agent_7, tick: 864}
  task_73: {agent: agent_4, tick: 919}
  task_74: {agent: agent_5, tick: 579}
  task_75: {agent: agent_8, tick: 623}
  task_76: {agent: agent_8, tick: 308}
  task_77: {agent: agent_2, tick: 895}
  task_78: {agent: agent_6, tick: 837}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_8, tick: 78}
  task_81: {agent: agent_9, tick: 851}
  task_82: {agent: agent_2, tick: 300}
  task_83: {agent: agent_9, tick: 488}
  task_84: {agent: agent_2, tick: 429}
  task_85: {agent: agent_0, tick: 603}
  task_86: {agent: agent_8, tick: 963}
  task_87: {agent: agent_7, tick: 136}
  task_88: {agent: agent_6, tick: 524}
  task_89: {agent: agent_5, tick: 921}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_0, tick: 458}
  task_92: {agent: agent_4, tick: 332}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_2, tick: 566}
  task_95: {agent: agent_8, tick: 116}
  task_96: {agent: agent_9, tick: 638}
  task_97: {agent: agent_7, tick: 534}
  task_98: {agent: agent_5, tick: 138}
  task_99: {agent: agent_5, tick: 390}
wall_time_s: 0.407600857
