mission: problem_2
approach: planner
seed: 122008
makespan_ticks: 780
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 167, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_6, tick: 453, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 365}
  task_1: {agent: agent_7, tick: 729}
  task_2: {agent: agent_2, tick: 779}
  task_3: {agent: agent_4, tick: 547}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_2, tick: 743}
  task_6: {agent: agent_0, tick: 271}
  task_7: {agent: agent_7, tick: 404}
  task_8: {agent: agent_9, tick: 665}
  task_9: {agent: agent_1, tick: 361}
  task_10: {agent: agent_1, tick: 413}
  task_11: {agent: agent_3, tick: 261}
  task_12: {agent: agent_6, tick: 240}
  task_13: {agent: agent_9, tick: 257}
  task_14: {agent: agent_6, tick: 298}
  task_15: {agent: agent_8, tick: 429}
  task_16: {agent: agent_5, tick: 106}
  task_17: {agent: agent_7, tick: 545}
  task_18: {agent: agent_4, tick: 765}
  task_19: {agent: agent_5, tick: 777}
  task_20: {agent: agent_6, tick: 357}
  task_21: {agent: agent_3, tick: 363}
  task_22: {agent: agent_0, tick: 752}
  task_23: {agent: agent_0, tick: 447}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_2, tick: 30}
  task_26: {agent: agent_0, tick: 585}
  task_27: {agent: agent_4, tick: 74}
  task_28: {agent: agent_6, tick: 534}
  task_29: {agent: agent_0, tick: 127}
  task_30: {agent: agent_2, tick: 118}
  task_31: {agent: agent_0, tick: 370}
  task_32: {agent: agent_4, tick: 146}
  task_33: {agent: agent_6, tick: 155}
  task_34: {agent: agent_3, tick: 664}
  task_35: {agent: agent_3, tick: 411}
  task_36: {agent: agent_3, tick: 621}
  task_37: {agent: agent_0, tick: 613}
  task_38: {agent: agent_5, tick: 58}
  task_39: {agent: agent_3, tick: 772}
  task_40: {agent: agent_4, tick: 590}
  task_41: {agent: agent_7, tick: 586}
  task_42: {agent: agent_2, tick: 371}
  task_43: {agent: agent_7, tick: 367}
  task_44: {agent: agent_4, tick: 331}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 666}
  task_47: {agent: agent_6, tick: 78}
  task_48: {agent: agent_9, tick: 276}
  task_49: {agent: agent_5, tick: 355}
  task_50: {agent: agent_4, tick: 52}
  task_51: {agent: agent_9, tick: 400}
  task_52: {agent: agent_4, tick: 270}
  task_53: {agent: agent_4, tick: 692}
  task_54: {agent: agent_1, tick: 591}
  task_55: {agent: agent_4, tick: 658}
  task_56: {agent: agent_3, tick: 308}
  task_57: {agent: agent_5, tick: 599}
  task_58: {agent: agent_5, tick: 654}
  task_59: {agent: agent_2, tick: 605}
  task_60: {agent: agent_0, tick: 324}
  task_61: {agent: agent_9, tick: 716}
  task_62: {agent: agent_7, tick: 291}
  task_63: {agent: agent_1, tick: 297}
  task_64: {agent: agent_2, tick: 244}
  task_65: {agent: agent_5, tick: 232}
  task_66: {agent: agent_1, tick: 121}
  task_67: {agent: agent_1, tick: 222}
  task_68: {agent: agent_7, tick: 706}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_6, tick: 558}
  task_71: {agent: agent_9, tick: 345}
  task_72: {agent: agent_1, tick: 80}
  task_73: {agent: agent_3, tick: 74}
  task_74: {agent: agent_3, tick: 577}
  task_75: {agent: agent_3, tick: 144}
  task_76: {agent: agent_8, tick: 109}
  task_77: {agent: agent_6, tick: 422}
  task_78: {agent: agent_4, tick: 401}
  task_79: {agent: agent_5, tick: 681}
  task_80: {agent: agent_8, tick: 630}
  task_81: {agent: agent_8, tick: 567}
  task_82: {agent: agent_2, tick: 417}
  task_83: {agent: agent_8, tick: 144}
  task_84: {agent: agent_6, tick: 767}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_8, tick: 770}
  task_87: {agent: agent_1, tick: 666}
  task_88: {agent: agent_6, tick: 615}
  task_89: {agent: agent_6, tick: 692}
  task_90: {agent: agent_5, tick: 433}
  task_91: {agent: agent_9, tick: 573}
  task_92: {agent: agent_4, tick: 122}
  task_93: {agent: agent_2, tick: 89}
  task_94: {agent: agent_2, tick: 681}
  task_95: {agent: agent_8, tick: 245}
  task_96: {agent: agent_1, tick: 751}
  task_97: {agent: agent_0, tick: 696}
  task_98: {agent: agent_8, tick: 703}
  task_99: {agent: agent_8, tick: 308}
wall_time_s: 0.389171105
