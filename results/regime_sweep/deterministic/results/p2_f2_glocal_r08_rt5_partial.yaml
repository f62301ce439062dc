mission: problem_2
approach: glocal
seed: 122008
makespan_ticks: 678
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 167, repaired_by: agents, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_5, tick: 485, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 367}
  task_1: {agent: agent_7, tick: 407}
  task_2: {agent: agent_3, tick: 241}
  task_3: {agent: agent_6, tick: 592}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_3, tick: 205}
  task_6: {agent: agent_1, tick: 591}
  task_7: {agent: agent_0, tick: 591}
  task_8: {agent: agent_4, tick: 406}
  task_9: {agent: agent_7, tick: 355}
  task_10: {agent: agent_1, tick: 264}
  task_11: {agent: agent_3, tick: 342}
  task_12: {agent: agent_6, tick: 202}
  task_13: {agent: agent_3, tick: 289}
  task_14: {agent: agent_6, tick: 556}
  task_15: {agent: agent_8, tick: 431}
  task_16: {agent: agent_5, tick: 106}
  task_17: {agent: agent_0, tick: 179}
  task_18: {agent: agent_9, tick: 250}
  task_19: {agent: agent_8, tick: 230}
  task_20: {agent: agent_0, tick: 548}
  task_21: {agent: agent_4, tick: 239}
  task_22: {agent: agent_9, tick: 185}
  task_23: {agent: agent_8, tick: 649}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_2, tick: 30}
  task_26: {agent: agent_0, tick: 437}
  task_27: {agent: agent_4, tick: 74}
  task_28: {agent: agent_2, tick: 522}
  task_29: {agent: agent_0, tick: 127}
  task_30: {agent: agent_2, tick: 118}
  task_31: {agent: agent_0, tick: 314}
  task_32: {agent: agent_4, tick: 146}
  task_33: {agent: agent_6, tick: 155}
  task_34: {agent: agent_8, tick: 586}
  task_35: {agent: agent_3, tick: 467}
  task_36: {agent: agent_8, tick: 542}
  task_37: {agent: agent_0, tick: 465}
  task_38: {agent: agent_5, tick: 58}
  task_39: {agent: agent_2, tick: 446}
  task_40: {agent: agent_5, tick: 520}
  task_41: {agent: agent_7, tick: 473}
  task_42: {agent: agent_6, tick: 383}
  task_43: {agent: agent_5, tick: 403}
  task_44: {agent: agent_3, tick: 677}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_0, tick: 274}
  task_47: {agent: agent_6, tick: 78}
  task_48: {agent: agent_4, tick: 315}
  task_49: {agent: agent_4, tick: 458}
  task_50: {agent: agent_4, tick: 52}
  task_51: {agent: agent_9, tick: 300}
  task_52: {agent: agent_0, tick: 380}
  task_53: {agent: agent_9, tick: 339}
  task_54: {agent: agent_1, tick: 427}
  task_55: {agent: agent_3, tick: 530}
  task_56: {agent: agent_4, tick: 283}
  task_57: {agent: agent_2, tick: 317}
  task_58: {agent: agent_3, tick: 624}
  task_59: {agent: agent_2, tick: 286}
  task_60: {agent: agent_0, tick: 249}
  task_61: {agent: agent_4, tick: 591}
  task_62: {agent: agent_7, tick: 507}
  task_63: {agent: agent_7, tick: 595}
  task_64: {agent: agent_2, tick: 185}
  task_65: {agent: agent_5, tick: 172}
  task_66: {agent: agent_1, tick: 121}
  task_67: {agent: agent_1, tick: 173}
  task_68: {agent: agent_7, tick: 187}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_2, tick: 546}
  task_71: {agent: agent_9, tick: 438}
  task_72: {agent: agent_1, tick: 80}
  task_73: {agent: agent_3, tick: 74}
  task_74: {agent: agent_3, tick: 403}
  task_75: {agent: agent_3, tick: 144}
  task_76: {agent: agent_8, tick: 109}
  task_77: {agent: agent_5, tick: 475}
  task_78: {agent: agent_2, tick: 393}
  task_79: {agent: agent_3, tick: 563}
  task_80: {agent: agent_5, tick: 247}
  task_81: {agent: agent_0, tick: 621}
  task_82: {agent: agent_6, tick: 318}
  task_83: {agent: agent_8, tick: 144}
  task_84: {agent: agent_6, tick: 446}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_5, tick: 360}
  task_87: {agent: agent_1, tick: 373}
  task_88: {agent: agent_2, tick: 603}
  task_89: {agent: agent_6, tick: 516}
  task_90: {agent: agent_4, tick: 536}
  task_91: {agent: agent_9, tick: 513}
  task_92: {agent: agent_4, tick: 122}
  task_93: {agent: agent_2, tick: 89}
  task_94: {agent: agent_3, tick: 443}
  task_95: {agent: agent_8, tick: 264}
  task_96: {agent: agent_1, tick: 483}
  task_97: {agent: agent_7, tick: 250}
  task_98: {agent: agent_8, tick: 333}
  task_99: {agent: agent_5, tick: 327}
wall_time_s: 0.221574008
