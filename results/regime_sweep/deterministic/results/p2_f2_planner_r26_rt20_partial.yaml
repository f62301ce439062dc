mission: problem_2
approach: planner
seed: 122026
makespan_ticks: 766
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 181, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_4, tick: 530, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 270}
  task_1: {agent: agent_9, tick: 305}
  task_2: {agent: agent_3, tick: 135}
  task_3: {agent: agent_5, tick: 527}
  task_4: {agent: agent_7, tick: 636}
  task_5: {agent: agent_2, tick: 526}
  task_6: {agent: agent_9, tick: 97}
  task_7: {agent: agent_7, tick: 280}
  task_8: {agent: agent_8, tick: 153}
  task_9: {agent: agent_1, tick: 341}
  task_10: {agent: agent_9, tick: 604}
  task_11: {agent: agent_3, tick: 464}
  task_12: {agent: agent_0, tick: 143}
  task_13: {agent: agent_3, tick: 495}
  task_14: {agent: agent_5, tick: 461}
  task_15: {agent: agent_3, tick: 696}
  task_16: {agent: agent_8, tick: 462}
  task_17: {agent: agent_9, tick: 434}
  task_18: {agent: agent_4, tick: 305}
  task_19: {agent: agent_5, tick: 743}
  task_20: {agent: agent_0, tick: 496}
  task_21: {agent: agent_3, tick: 594}
  task_22: {agent: agent_4, tick: 363}
  task_23: {agent: agent_1, tick: 72}
  task_24: {agent: agent_7, tick: 412}
  task_25: {agent: agent_2, tick: 748}
  task_26: {agent: agent_6, tick: 350}
  task_27: {agent: agent_8, tick: 279}
  task_28: {agent: agent_6, tick: 72}
  task_29: {agent: agent_0, tick: 64}
  task_30: {agent: agent_2, tick: 682}
  task_31: {agent: agent_1, tick: 412}
  task_32: {agent: agent_3, tick: 648}
  task_33: {agent: agent_2, tick: 306}
  task_34: {agent: agent_3, tick: 101}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_4, tick: 244}
  task_37: {agent: agent_0, tick: 229}
  task_38: {agent: agent_6, tick: 649}
  task_39: {agent: agent_6, tick: 230}
  task_40: {agent: agent_6, tick: 701}
  task_41: {agent: agent_1, tick: 235}
  task_42: {agent: agent_5, tick: 165}
  task_43: {agent: agent_0, tick: 593}
  task_44: {agent: agent_8, tick: 761}
  task_45: {agent: agent_0, tick: 763}
  task_46: {agent: agent_9, tick: 274}
  task_47: {agent: agent_6, tick: 139}
  task_48: {agent: agent_4, tick: 517}
  task_49: {agent: agent_8, tick: 247}
  task_50: {agent: agent_8, tick: 314}
  task_51: {agent: agent_0, tick: 284}
  task_52: {agent: agent_0, tick: 265}
  task_53: {agent: agent_3, tick: 356}
  task_54: {agent: agent_1, tick: 158}
  task_55: {agent: agent_3, tick: 290}
  task_56: {agent: agent_4, tick: 485}
  task_57: {agent: agent_2, tick: 434}
  task_58: {agent: agent_8, tick: 597}
  task_59: {agent: agent_6, tick: 765}
  task_60: {agent: agent_0, tick: 403}
  task_61: {agent: agent_4, tick: 763}
  task_62: {agent: agent_7, tick: 91}
  task_63: {agent: agent_7, tick: 593}
  task_64: {agent: agent_2, tick: 637}
  task_65: {agent: agent_6, tick: 493}
  task_66: {agent: agent_9, tick: 378}
  task_67: {agent: agent_7, tick: 54}
  task_68: {agent: agent_9, tick: 494}
  task_69: {agent: agent_5, tick: 584}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 163}
  task_72: {agent: agent_0, tick: 328}
  task_73: {agent: agent_6, tick: 310}
  task_74: {agent: agent_3, tick: 412}
  task_75: {agent: agent_3, tick: 340}
  task_76: {agent: agent_8, tick: 397}
  task_77: {agent: agent_6, tick: 423}
  task_78: {agent: agent_2, tick: 390}
  task_79: {agent: agent_5, tick: 489}
  task_80: {agent: agent_5, tick: 350}
  task_81: {agent: agent_6, tick: 519}
  task_82: {agent: agent_2, tick: 142}
  task_83: {agent: agent_4, tick: 683}
  task_84: {agent: agent_5, tick: 92}
  task_85: {agent: agent_4, tick: 425}
  task_86: {agent: agent_5, tick: 407}
  task_87: {agent: agent_0, tick: 672}
  task_88: {agent: agent_6, tick: 582}
  task_89: {agent: agent_4, tick: 643}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_4, tick: 108}
  task_92: {agent: agent_8, tick: 74}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_2, tick: 592}
  task_95: {agent: agent_8, tick: 673}
  task_96: {agent: agent_1, tick: 628}
  task_97: {agent: agent_1, tick: 726}
  task_98: {agent: agent_3, tick: 764}
  task_99: {agent: agent_5, tick: 668}
wall_time_s: 0.312353832
