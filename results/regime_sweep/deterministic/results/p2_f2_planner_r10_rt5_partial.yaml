mission: problem_2
approach: planner
seed: 122010
makespan_ticks: 735
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 234, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_9, tick: 528, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_4, tick: 455}
  task_1: {agent: agent_8, tick: 274}
  task_2: {agent: agent_5, tick: 415}
  task_3: {agent: agent_5, tick: 44}
  task_4: {agent: agent_8, tick: 507}
  task_5: {agent: agent_2, tick: 695}
  task_6: {agent: agent_1, tick: 162}
  task_7: {agent: agent_7, tick: 333}
  task_8: {agent: agent_0, tick: 424}
  task_9: {agent: agent_9, tick: 619}
  task_10: {agent: agent_7, tick: 450}
  task_11: {agent: agent_5, tick: 382}
  task_12: {agent: agent_6, tick: 582}
  task_13: {agent: agent_0, tick: 495}
  task_14: {agent: agent_5, tick: 77}
  task_15: {agent: agent_5, tick: 705}
  task_16: {agent: agent_3, tick: 341}
  task_17: {agent: agent_1, tick: 360}
  task_18: {agent: agent_0, tick: 234}
  task_19: {agent: agent_8, tick: 150}
  task_20: {agent: agent_0, tick: 79}
  task_21: {agent: agent_5, tick: 528}
  task_22: {agent: agent_3, tick: 673}
  task_23: {agent: agent_7, tick: 221}
  task_24: {agent: agent_1, tick: 72}
  task_25: {agent: agent_2, tick: 284}
  task_26: {agent: agent_6, tick: 206}
  task_27: {agent: agent_4, tick: 615}
  task_28: {agent: agent_6, tick: 488}
  task_29: {agent: agent_9, tick: 477}
  task_30: {agent: agent_3, tick: 100}
  task_31: {agent: agent_7, tick: 144}
  task_32: {agent: agent_5, tick: 729}
  task_33: {agent: agent_2, tick: 462}
  task_34: {agent: agent_3, tick: 178}
  task_35: {agent: agent_5, tick: 263}
  task_36: {agent: agent_3, tick: 614}
  task_37: {agent: agent_8, tick: 685}
  task_38: {agent: agent_3, tick: 382}
  task_39: {agent: agent_6, tick: 629}
  task_40: {agent: agent_3, tick: 433}
  task_41: {agent: agent_1, tick: 614}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_7, tick: 700}
  task_44: {agent: agent_8, tick: 727}
  task_45: {agent: agent_4, tick: 197}
  task_46: {agent: agent_0, tick: 145}
  task_47: {agent: agent_0, tick: 719}
  task_48: {agent: agent_3, tick: 76}
  task_49: {agent: agent_4, tick: 687}
  task_50: {agent: agent_4, tick: 594}
  task_51: {agent: agent_6, tick: 406}
  task_52: {agent: agent_9, tick: 44}
  task_53: {agent: agent_3, tick: 197}
  task_54: {agent: agent_7, tick: 53}
  task_55: {agent: agent_5, tick: 157}
  task_56: {agent: agent_8, tick: 407}
  task_57: {agent: agent_3, tick: 520}
  task_58: {agent: agent_3, tick: 488}
  task_59: {agent: agent_6, tick: 158}
  task_60: {agent: agent_9, tick: 323}
  task_61: {agent: agent_0, tick: 369}
  task_62: {agent: agent_9, tick: 409}
  task_63: {agent: agent_1, tick: 704}
  task_64: {agent: agent_6, tick: 369}
  task_65: {agent: agent_4, tick: 264}
  task_66: {agent: agent_1, tick: 407}
  task_67: {agent: agent_1, tick: 285}
  task_68: {agent: agent_5, tick: 316}
  task_69: {agent: agent_8, tick: 489}
  task_70: {agent: agent_4, tick: 143}
  task_71: {agent: agent_9, tick: 159}
  task_72: {agent: agent_9, tick: 506}
  task_73: {agent: agent_0, tick: 638}
  task_74: {agent: agent_5, tick: 224}
  task_75: {agent: agent_5, tick: 600}
  task_76: {agent: agent_8, tick: 229}
  task_77: {agent: agent_6, tick: 77}
  task_78: {agent: agent_2, tick: 589}
  task_79: {agent: agent_3, tick: 290}
  task_80: {agent: agent_4, tick: 404}
  task_81: {agent: agent_6, tick: 718}
  task_82: {agent: agent_2, tick: 203}
  task_83: {agent: agent_9, tick: 103}
  task_84: {agent: agent_2, tick: 359}
  task_85: {agent: agent_3, tick: 734}
  task_86: {agent: agent_4, tick: 125}
  task_87: {agent: agent_1, tick: 474}
  task_88: {agent: agent_4, tick: 338}
  task_89: {agent: agent_4, tick: 76}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_8, tick: 335}
  task_92: {agent: agent_8, tick: 587}
  task_93: {agent: agent_3, tick: 65}
  task_94: {agent: agent_6, tick: 325}
  task_95: {agent: agent_4, tick: 294}
  task_96: {agent: agent_7, tick: 618}
  task_97: {agent: agent_5, tick: 451}
  task_98: {agent: agent_4, tick: 504}
  task_99: {agent: agent_8, tick: 74}
wall_time_s: 0.33299659
