mission: problem_2
approach: adaptive
seed: 122003
makespan_ticks: 733
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 250, repaired_by: agents, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_3, tick: 444, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_4, tick: 602}
  task_1: {agent: agent_1, tick: 561}
  task_2: {agent: agent_6, tick: 628}
  task_3: {agent: agent_6, tick: 174}
  task_4: {agent: agent_0, tick: 322}
  task_5: {agent: agent_2, tick: 420}
  task_6: {agent: agent_7, tick: 117}
  task_7: {agent: agent_9, tick: 196}
  task_8: {agent: agent_0, tick: 479}
  task_9: {agent: agent_1, tick: 510}
  task_10: {agent: agent_7, tick: 344}
  task_11: {agent: agent_5, tick: 146}
  task_12: {agent: agent_0, tick: 81}
  task_13: {agent: agent_0, tick: 212}
  task_14: {agent: agent_4, tick: 326}
  task_15: {agent: agent_8, tick: 695}
  task_16: {agent: agent_4, tick: 295}
  task_17: {agent: agent_7, tick: 53}
  task_18: {agent: agent_6, tick: 601}
  task_19: {agent: agent_3, tick: 290}
  task_20: {agent: agent_9, tick: 88}
  task_21: {agent: agent_5, tick: 248}
  task_22: {agent: agent_8, tick: 380}
  task_23: {agent: agent_7, tick: 216}
  task_24: {agent: agent_7, tick: 551}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_6, tick: 238}
  task_27: {agent: agent_4, tick: 531}
  task_28: {agent: agent_6, tick: 61}
  task_29: {agent: agent_8, tick: 62}
  task_30: {agent: agent_5, tick: 277}
  task_31: {agent: agent_1, tick: 163}
  task_32: {agent: agent_4, tick: 515}
  task_33: {agent: agent_6, tick: 304}
  task_34: {agent: agent_8, tick: 452}
  task_35: {agent: agent_5, tick: 42}
  task_36: {agent: agent_8, tick: 484}
  task_37: {agent: agent_0, tick: 113}
  task_38: {agent: agent_5, tick: 612}
  task_39: {agent: agent_3, tick: 167}
  task_40: {agent: agent_3, tick: 37}
  task_41: {agent: agent_1, tick: 670}
  task_42: {agent: agent_2, tick: 251}
  task_43: {agent: agent_1, tick: 324}
  task_44: {agent: agent_8, tick: 167}
  task_45: {agent: agent_9, tick: 160}
  task_46: {agent: agent_1, tick: 123}
  task_47: {agent: agent_3, tick: 118}
  task_48: {agent: agent_0, tick: 579}
  task_49: {agent: agent_8, tick: 632}
  task_50: {agent: agent_8, tick: 571}
  task_51: {agent: agent_9, tick: 483}
  task_52: {agent: agent_0, tick: 149}
  task_53: {agent: agent_0, tick: 631}
  task_54: {agent: agent_1, tick: 260}
  task_55: {agent: agent_4, tick: 123}
  task_56: {agent: agent_5, tick: 193}
  task_57: {agent: agent_4, tick: 169}
  task_58: {agent: agent_8, tick: 246}
  task_59: {agent: agent_4, tick: 233}
  task_60: {agent: agent_9, tick: 357}
  task_61: {agent: agent_0, tick: 531}
  task_62: {agent: agent_9, tick: 235}
  task_63: {agent: agent_7, tick: 413}
  task_64: {agent: agent_2, tick: 631}
  task_65: {agent: agent_3, tick: 394}
  task_66: {agent: agent_1, tick: 403}
  task_67: {agent: agent_8, tick: 732}
  task_68: {agent: agent_1, tick: 602}
  task_69: {agent: agent_5, tick: 561}
  task_70: {agent: agent_4, tick: 362}
  task_71: {agent: agent_6, tick: 479}
  task_72: {agent: agent_1, tick: 363}
  task_73: {agent: agent_9, tick: 448}
  task_74: {agent: agent_5, tick: 94}
  task_75: {agent: agent_8, tick: 309}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_5, tick: 674}
  task_78: {agent: agent_2, tick: 532}
  task_79: {agent: agent_8, tick: 106}
  task_80: {agent: agent_5, tick: 457}
  task_81: {agent: agent_4, tick: 633}
  task_82: {agent: agent_6, tick: 409}
  task_83: {agent: agent_0, tick: 351}
  task_84: {agent: agent_2, tick: 177}
  task_85: {agent: agent_3, tick: 585}
  task_86: {agent: agent_4, tick: 397}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_5, tick: 501}
  task_89: {agent: agent_6, tick: 127}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_0, tick: 293}
  task_92: {agent: agent_0, tick: 400}
  task_93: {agent: agent_5, tick: 312}
  task_94: {agent: agent_2, tick: 358}
  task_95: {agent: agent_3, tick: 423}
  task_96: {agent: agent_7, tick: 632}
  task_97: {agent: agent_8, tick: 405}
  task_98: {agent: agent_3, tick: 350}
  task_99: {agent: agent_4, tick: 456}
wall_time_s: 0.122704614
