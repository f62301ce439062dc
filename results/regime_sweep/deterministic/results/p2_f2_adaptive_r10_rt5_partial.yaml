mission: problem_2
approach: adaptive
seed: 122010
makespan_ticks: 666
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 234, repaired_by: agents, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_9, tick: 549, repaired_by: agents, cause: injected, kind: partial, capability: camera}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_4, tick: 453}
  task_1: {agent: agent_7, tick: 561}
  task_2: {agent: agent_5, tick: 470}
  task_3: {agent: agent_5, tick: 44}
  task_4: {agent: agent_1, tick: 532}
  task_5: {agent: agent_6, tick: 417}
  task_6: {agent: agent_1, tick: 162}
  task_7: {agent: agent_7, tick: 397}
  task_8: {agent: agent_3, tick: 463}
  task_9: {agent: agent_1, tick: 311}
  task_10: {agent: agent_7, tick: 644}
  task_11: {agent: agent_5, tick: 312}
  task_12: {agent: agent_9, tick: 526}
  task_13: {agent: agent_6, tick: 573}
  task_14: {agent: agent_5, tick: 77}
  task_15: {agent: agent_4, tick: 558}
  task_16: {agent: agent_8, tick: 316}
  task_17: {agent: agent_1, tick: 572}
  task_18: {agent: agent_0, tick: 234}
  task_19: {agent: agent_8, tick: 150}
  task_20: {agent: agent_0, tick: 79}
  task_21: {agent: agent_5, tick: 578}
  task_22: {agent: agent_9, tick: 371}
  task_23: {agent: agent_7, tick: 221}
  task_24: {agent: agent_1, tick: 72}
  task_25: {agent: agent_3, tick: 292}
  task_26: {agent: agent_6, tick: 206}
  task_27: {agent: agent_4, tick: 578}
  task_28: {agent: agent_2, tick: 390}
  task_29: {agent: agent_0, tick: 358}
  task_30: {agent: agent_3, tick: 100}
  task_31: {agent: agent_7, tick: 144}
  task_32: {agent: agent_3, tick: 574}
  task_33: {agent: agent_6, tick: 272}
  task_34: {agent: agent_3, tick: 178}
  task_35: {agent: agent_5, tick: 421}
  task_36: {agent: agent_5, tick: 351}
  task_37: {agent: agent_8, tick: 360}
  task_38: {agent: agent_2, tick: 339}
  task_39: {agent: agent_2, tick: 455}
  task_40: {agent: agent_6, tick: 307}
  task_41: {agent: agent_7, tick: 422}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_7, tick: 361}
  task_44: {agent: agent_8, tick: 441}
  task_45: {agent: agent_4, tick: 197}
  task_46: {agent: agent_0, tick: 145}
  task_47: {agent: agent_8, tick: 665}
  task_48: {agent: agent_3, tick: 76}
  task_49: {agent: agent_3, tick: 516}
  task_50: {agent: agent_3, tick: 550}
  task_51: {agent: agent_6, tick: 334}
  task_52: {agent: agent_9, tick: 44}
  task_53: {agent: agent_3, tick: 197}
  task_54: {agent: agent_7, tick: 53}
  task_55: {agent: agent_5, tick: 157}
  task_56: {agent: agent_5, tick: 523}
  task_57: {agent: agent_2, tick: 579}
  task_58: {agent: agent_8, tick: 520}
  task_59: {agent: agent_6, tick: 158}
  task_60: {agent: agent_6, tick: 533}
  task_61: {agent: agent_3, tick: 408}
  task_62: {agent: agent_1, tick: 426}
  task_63: {agent: agent_1, tick: 248}
  task_64: {agent: agent_6, tick: 473}
  task_65: {agent: agent_4, tick: 250}
  task_66: {agent: agent_7, tick: 457}
  task_67: {agent: agent_1, tick: 389}
  task_68: {agent: agent_7, tick: 538}
  task_69: {agent: agent_8, tick: 570}
  task_70: {agent: agent_4, tick: 143}
  task_71: {agent: agent_9, tick: 159}
  task_72: {agent: agent_7, tick: 297}
  task_73: {agent: agent_9, tick: 476}
  task_74: {agent: agent_5, tick: 224}
  task_75: {agent: agent_5, tick: 398}
  task_76: {agent: agent_8, tick: 229}
  task_77: {agent: agent_6, tick: 77}
  task_78: {agent: agent_2, tick: 534}
  task_79: {agent: agent_8, tick: 265}
  task_80: {agent: agent_4, tick: 389}
  task_81: {agent: agent_4, tick: 409}
  task_82: {agent: agent_2, tick: 203}
  task_83: {agent: agent_9, tick: 103}
  task_84: {agent: agent_2, tick: 269}
  task_85: {agent: agent_9, tick: 286}
  task_86: {agent: agent_4, tick: 125}
  task_87: {agent: agent_1, tick: 514}
  task_88: {agent: agent_4, tick: 323}
  task_89: {agent: agent_4, tick: 76}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_0, tick: 460}
  task_92: {agent: agent_3, tick: 338}
  task_93: {agent: agent_3, tick: 65}
  task_94: {agent: agent_5, tick: 264}
  task_95: {agent: agent_4, tick: 279}
  task_96: {agent: agent_8, tick: 414}
  task_97: {agent: agent_9, tick: 315}
  task_98: {agent: agent_4, tick: 502}
  task_99: {agent: agent_8, tick: 74}
wall_time_s: 0.152106153
