mission: problem_2
approach: planner
seed: 122021
makespan_ticks: 725
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 160, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 442, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 89}
  task_1: {agent: agent_1, tick: 373}
  task_2: {agent: agent_3, tick: 419}
  task_3: {agent: agent_6, tick: 66}
  task_4: {agent: agent_9, tick: 481}
  task_5: {agent: agent_3, tick: 325}
  task_6: {agent: agent_7, tick: 81}
  task_7: {agent: agent_9, tick: 131}
  task_8: {agent: agent_0, tick: 134}
  task_9: {agent: agent_5, tick: 682}
  task_10: {agent: agent_1, tick: 710}
  task_11: {agent: agent_8, tick: 537}
  task_12: {agent: agent_0, tick: 560}
  task_13: {agent: agent_9, tick: 658}
  task_14: {agent: agent_2, tick: 243}
  task_15: {agent: agent_5, tick: 327}
  task_16: {agent: agent_4, tick: 238}
  task_17: {agent: agent_7, tick: 516}
  task_18: {agent: agent_3, tick: 392}
  task_19: {agent: agent_3, tick: 644}
  task_20: {agent: agent_9, tick: 88}
  task_21: {agent: agent_5, tick: 554}
  task_22: {agent: agent_8, tick: 434}
  task_23: {agent: agent_7, tick: 412}
  task_24: {agent: agent_1, tick: 72}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_3, tick: 157}
  task_27: {agent: agent_4, tick: 87}
  task_28: {agent: agent_6, tick: 503}
  task_29: {agent: agent_6, tick: 572}
  task_30: {agent: agent_5, tick: 495}
  task_31: {agent: agent_1, tick: 297}
  task_32: {agent: agent_4, tick: 72}
  task_33: {agent: agent_2, tick: 391}
  task_34: {agent: agent_4, tick: 724}
  task_35: {agent: agent_8, tick: 618}
  task_36: {agent: agent_8, tick: 487}
  task_37: {agent: agent_0, tick: 591}
  task_38: {agent: agent_4, tick: 586}
  task_39: {agent: agent_2, tick: 512}
  task_40: {agent: agent_3, tick: 51}
  task_41: {agent: agent_0, tick: 395}
  task_42: {agent: agent_5, tick: 290}
  task_43: {agent: agent_7, tick: 621}
  task_44: {agent: agent_4, tick: 403}
  task_45: {agent: agent_6, tick: 714}
  task_46: {agent: agent_1, tick: 341}
  task_47: {agent: agent_9, tick: 307}
  task_48: {agent: agent_9, tick: 677}
  task_49: {agent: agent_5, tick: 408}
  task_50: {agent: agent_5, tick: 442}
  task_51: {agent: agent_0, tick: 685}
  task_52: {agent: agent_6, tick: 100}
  task_53: {agent: agent_9, tick: 614}
  task_54: {agent: agent_7, tick: 668}
  task_55: {agent: agent_3, tick: 534}
  task_56: {agent: agent_5, tick: 598}
  task_57: {agent: agent_4, tick: 292}
  task_58: {agent: agent_3, tick: 106}
  task_59: {agent: agent_2, tick: 327}
  task_60: {agent: agent_6, tick: 286}
  task_61: {agent: agent_0, tick: 215}
  task_62: {agent: agent_7, tick: 260}
  task_63: {agent: agent_1, tick: 649}
  task_64: {agent: agent_6, tick: 227}
  task_65: {agent: agent_6, tick: 618}
  task_66: {agent: agent_7, tick: 562}
  task_67: {agent: agent_0, tick: 438}
  task_68: {agent: agent_1, tick: 560}
  task_69: {agent: agent_8, tick: 201}
  task_70: {agent: agent_6, tick: 659}
  task_71: {agent: agent_0, tick: 339}
  task_72: {agent: agent_1, tick: 490}
  task_73: {agent: agent_0, tick: 650}
  task_74: {agent: agent_8, tick: 597}
  task_75: {agent: agent_4, tick: 675}
  task_76: {agent: agent_8, tick: 261}
  task_77: {agent: agent_4, tick: 542}
  task_78: {agent: agent_4, tick: 368}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_8, tick: 78}
  task_81: {agent: agent_9, tick: 200}
  task_82: {agent: agent_5, tick: 225}
  task_83: {agent: agent_6, tick: 337}
  task_84: {agent: agent_2, tick: 642}
  task_85: {agent: agent_8, tick: 376}
  task_86: {agent: agent_8, tick: 717}
  task_87: {agent: agent_7, tick: 136}
  task_88: {agent: agent_2, tick: 723}
  task_89: {agent: agent_6, tick: 413}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 562}
  task_92: {agent: agent_0, tick: 275}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_3, tick: 263}
  task_95: {agent: agent_8, tick: 116}
  task_96: {agent: agent_9, tick: 360}
  task_97: {agent: agent_1, tick: 264}
  task_98: {agent: agent_5, tick: 138}
  task_99: {agent: agent_3, tick: 717}
wall_time_s: 0.402791469
