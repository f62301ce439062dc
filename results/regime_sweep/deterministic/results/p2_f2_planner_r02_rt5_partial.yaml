mission: problem_2
approach: planner
seed: 122002
makespan_ticks: 734
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 181, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_9, tick: 581, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 480}
  task_1: {agent: agent_1, tick: 161}
  task_2: {agent: agent_4, tick: 291}
  task_3: {agent: agent_5, tick: 131}
  task_4: {agent: agent_9, tick: 265}
  task_5: {agent: agent_4, tick: 390}
  task_6: {agent: agent_7, tick: 491}
  task_7: {agent: agent_7, tick: 134}
  task_8: {agent: agent_3, tick: 721}
  task_9: {agent: agent_1, tick: 265}
  task_10: {agent: agent_7, tick: 321}
  task_11: {agent: agent_8, tick: 427}
  task_12: {agent: agent_6, tick: 139}
  task_13: {agent: agent_4, tick: 565}
  task_14: {agent: agent_6, tick: 345}
  task_15: {agent: agent_8, tick: 648}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_5, tick: 414}
  task_18: {agent: agent_4, tick: 161}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_0, tick: 664}
  task_21: {agent: agent_8, tick: 529}
  task_22: {agent: agent_9, tick: 422}
  task_23: {agent: agent_1, tick: 395}
  task_24: {agent: agent_1, tick: 690}
  task_25: {agent: agent_6, tick: 650}
  task_26: {agent: agent_0, tick: 733}
  task_27: {agent: agent_4, tick: 650}
  task_28: {agent: agent_2, tick: 275}
  task_29: {agent: agent_8, tick: 731}
  task_30: {agent: agent_2, tick: 457}
  task_31: {agent: agent_1, tick: 435}
  task_32: {agent: agent_5, tick: 443}
  task_33: {agent: agent_2, tick: 346}
  task_34: {agent: agent_4, tick: 433}
  task_35: {agent: agent_3, tick: 371}
  task_36: {agent: agent_4, tick: 333}
  task_37: {agent: agent_3, tick: 273}
  task_38: {agent: agent_6, tick: 385}
  task_39: {agent: agent_6, tick: 89}
  task_40: {agent: agent_6, tick: 436}
  task_41: {agent: agent_0, tick: 99}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_1, tick: 562}
  task_44: {agent: agent_3, tick: 232}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_0, tick: 215}
  task_47: {agent: agent_3, tick: 180}
  task_48: {agent: agent_9, tick: 161}
  task_49: {agent: agent_3, tick: 666}
  task_50: {agent: agent_4, tick: 628}
  task_51: {agent: agent_0, tick: 163}
  task_52: {agent: agent_9, tick: 44}
  task_53: {agent: agent_0, tick: 296}
  task_54: {agent: agent_9, tick: 629}
  task_55: {agent: agent_5, tick: 60}
  task_56: {agent: agent_8, tick: 474}
  task_57: {agent: agent_6, tick: 227}
  task_58: {agent: agent_5, tick: 343}
  task_59: {agent: agent_6, tick: 291}
  task_60: {agent: agent_9, tick: 331}
  task_61: {agent: agent_4, tick: 717}
  task_62: {agent: agent_7, tick: 48}
  task_63: {agent: agent_1, tick: 110}
  task_64: {agent: agent_6, tick: 519}
  task_65: {agent: agent_2, tick: 664}
  task_66: {agent: agent_7, tick: 676}
  task_67: {agent: agent_7, tick: 81}
  task_68: {agent: agent_9, tick: 234}
  task_69: {agent: agent_8, tick: 106}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_0, tick: 488}
  task_72: {agent: agent_8, tick: 129}
  task_73: {agent: agent_9, tick: 528}
  task_74: {agent: agent_4, tick: 528}
  task_75: {agent: agent_3, tick: 348}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_3, tick: 113}
  task_78: {agent: agent_5, tick: 269}
  task_79: {agent: agent_5, tick: 93}
  task_80: {agent: agent_5, tick: 721}
  task_81: {agent: agent_0, tick: 564}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_0, tick: 432}
  task_84: {agent: agent_2, tick: 557}
  task_85: {agent: agent_4, tick: 265}
  task_86: {agent: agent_8, tick: 267}
  task_87: {agent: agent_7, tick: 430}
  task_88: {agent: agent_2, tick: 714}
  task_89: {agent: agent_5, tick: 524}
  task_90: {agent: agent_6, tick: 720}
  task_91: {agent: agent_9, tick: 141}
  task_92: {agent: agent_0, tick: 409}
  task_93: {agent: agent_2, tick: 427}
  task_94: {agent: agent_4, tick: 477}
  task_95: {agent: agent_8, tick: 298}
  task_96: {agent: agent_9, tick: 684}
  task_97: {agent: agent_0, tick: 269}
  task_98: {agent: agent_3, tick: 529}
  task_99: {agent: agent_5, tick: 639}
wall_time_s: 0.364982431
