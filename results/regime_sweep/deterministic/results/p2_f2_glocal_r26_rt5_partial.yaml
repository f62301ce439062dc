mission: problem_2
approach: glocal
seed: 122026
makespan_ticks: 786
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 181, repaired_by: agents, cause: injected, kind: partial, capability: camera}
  - {agent: agent_4, tick: 363, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 339}
  task_1: {agent: agent_7, tick: 311}
  task_2: {agent: agent_3, tick: 135}
  task_3: {agent: agent_6, tick: 363}
  task_4: {agent: agent_9, tick: 268}
  task_5: {agent: agent_2, tick: 601}
  task_6: {agent: agent_9, tick: 97}
  task_7: {agent: agent_7, tick: 596}
  task_8: {agent: agent_8, tick: 153}
  task_9: {agent: agent_1, tick: 373}
  task_10: {agent: agent_1, tick: 324}
  task_11: {agent: agent_5, tick: 283}
  task_12: {agent: agent_0, tick: 143}
  task_13: {agent: agent_6, tick: 659}
  task_14: {agent: agent_6, tick: 396}
  task_15: {agent: agent_5, tick: 528}
  task_16: {agent: agent_3, tick: 483}
  task_17: {agent: agent_1, tick: 464}
  task_18: {agent: agent_0, tick: 530}
  task_19: {agent: agent_8, tick: 380}
  task_20: {agent: agent_6, tick: 455}
  task_21: {agent: agent_5, tick: 384}
  task_22: {agent: agent_0, tick: 403}
  task_23: {agent: agent_1, tick: 72}
  task_24: {agent: agent_7, tick: 454}
  task_25: {agent: agent_6, tick: 589}
  task_26: {agent: agent_6, tick: 243}
  task_27: {agent: agent_5, tick: 485}
  task_28: {agent: agent_6, tick: 72}
  task_29: {agent: agent_0, tick: 64}
  task_30: {agent: agent_5, tick: 414}
  task_31: {agent: agent_7, tick: 361}
  task_32: {agent: agent_5, tick: 189}
  task_33: {agent: agent_2, tick: 361}
  task_34: {agent: agent_3, tick: 101}
  task_35: {agent: agent_3, tick: 48}
  task_36: {agent: agent_4, tick: 275}
  task_37: {agent: agent_3, tick: 673}
  task_38: {agent: agent_2, tick: 289}
  task_39: {agent: agent_6, tick: 187}
  task_40: {agent: agent_4, tick: 429}
  task_41: {agent: agent_1, tick: 217}
  task_42: {agent: agent_5, tick: 165}
  task_43: {agent: agent_9, tick: 365}
  task_44: {agent: agent_3, tick: 785}
  task_45: {agent: agent_8, tick: 483}
  task_46: {agent: agent_0, tick: 317}
  task_47: {agent: agent_6, tick: 139}
  task_48: {agent: agent_3, tick: 185}
  task_49: {agent: agent_8, tick: 206}
  task_50: {agent: agent_5, tick: 463}
  task_51: {agent: agent_0, tick: 581}
  task_52: {agent: agent_4, tick: 393}
  task_53: {agent: agent_4, tick: 299}
  task_54: {agent: agent_1, tick: 158}
  task_55: {agent: agent_3, tick: 575}
  task_56: {agent: agent_5, tick: 329}
  task_57: {agent: agent_2, tick: 462}
  task_58: {agent: agent_3, tick: 639}
  task_59: {agent: agent_2, tick: 431}
  task_60: {agent: agent_0, tick: 291}
  task_61: {agent: agent_8, tick: 262}
  task_62: {agent: agent_7, tick: 91}
  task_63: {agent: agent_9, tick: 226}
  task_64: {agent: agent_4, tick: 231}
  task_65: {agent: agent_3, tick: 377}
  task_66: {agent: agent_1, tick: 510}
  task_67: {agent: agent_7, tick: 54}
  task_68: {agent: agent_7, tick: 187}
  task_69: {agent: agent_3, tick: 428}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 163}
  task_72: {agent: agent_9, tick: 302}
  task_73: {agent: agent_0, tick: 210}
  task_74: {agent: agent_4, tick: 187}
  task_75: {agent: agent_4, tick: 334}
  task_76: {agent: agent_3, tick: 261}
  task_77: {agent: agent_6, tick: 316}
  task_78: {agent: agent_3, tick: 750}
  task_79: {agent: agent_3, tick: 509}
  task_80: {agent: agent_8, tick: 664}
  task_81: {agent: agent_8, tick: 601}
  task_82: {agent: agent_2, tick: 142}
  task_83: {agent: agent_6, tick: 549}
  task_84: {agent: agent_5, tick: 92}
  task_85: {agent: agent_0, tick: 465}
  task_86: {agent: agent_8, tick: 431}
  task_87: {agent: agent_7, tick: 539}
  task_88: {agent: agent_2, tick: 222}
  task_89: {agent: agent_6, tick: 509}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_4, tick: 108}
  task_92: {agent: agent_8, tick: 74}
  task_93: {agent: agent_4, tick: 41}
  task_94: {agent: agent_2, tick: 539}
  task_95: {agent: agent_8, tick: 573}
  task_96: {agent: agent_1, tick: 599}
  task_97: {agent: agent_7, tick: 249}
  task_98: {agent: agent_5, tick: 595}
  task_99: {agent: agent_8, tick: 546}
wall_time_s: 0.167883637
