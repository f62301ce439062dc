mission: problem_2
approach: planner
seed: 122011
makespan_ticks: 886
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 385, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_3, tick: 636, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 371}
  task_1: {agent: agent_1, tick: 44}
  task_2: {agent: agent_6, tick: 855}
  task_3: {agent: agent_6, tick: 94}
  task_4: {agent: agent_1, tick: 369}
  task_5: {agent: agent_4, tick: 235}
  task_6: {agent: agent_7, tick: 296}
  task_7: {agent: agent_7, tick: 565}
  task_8: {agent: agent_0, tick: 867}
  task_9: {agent: agent_1, tick: 528}
  task_10: {agent: agent_7, tick: 137}
  task_11: {agent: agent_4, tick: 319}
  task_12: {agent: agent_8, tick: 831}
  task_13: {agent: agent_9, tick: 279}
  task_14: {agent: agent_6, tick: 58}
  task_15: {agent: agent_4, tick: 885}
  task_16: {agent: agent_5, tick: 305}
  task_17: {agent: agent_7, tick: 232}
  task_18: {agent: agent_6, tick: 828}
  task_19: {agent: agent_8, tick: 202}
  task_20: {agent: agent_0, tick: 307}
  task_21: {agent: agent_4, tick: 522}
  task_22: {agent: agent_4, tick: 610}
  task_23: {agent: agent_1, tick: 768}
  task_24: {agent: agent_5, tick: 872}
  task_25: {agent: agent_3, tick: 80}
  task_26: {agent: agent_8, tick: 875}
  task_27: {agent: agent_3, tick: 481}
  task_28: {agent: agent_5, tick: 250}
  task_29: {agent: agent_0, tick: 127}
  task_30: {agent: agent_2, tick: 783}
  task_31: {agent: agent_9, tick: 133}
  task_32: {agent: agent_3, tick: 541}
  task_33: {agent: agent_6, tick: 196}
  task_34: {agent: agent_4, tick: 180}
  task_35: {agent: agent_8, tick: 371}
  task_36: {agent: agent_4, tick: 269}
  task_37: {agent: agent_6, tick: 316}
  task_38: {agent: agent_2, tick: 252}
  task_39: {agent: agent_2, tick: 324}
  task_40: {agent: agent_6, tick: 137}
  task_41: {agent: agent_7, tick: 536}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_1, tick: 233}
  task_44: {agent: agent_5, tick: 774}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 333}
  task_47: {agent: agent_6, tick: 270}
  task_48: {agent: agent_9, tick: 167}
  task_49: {agent: agent_4, tick: 822}
  task_50: {agent: agent_3, tick: 516}
  task_51: {agent: agent_8, tick: 465}
  task_52: {agent: agent_0, tick: 571}
  task_53: {agent: agent_4, tick: 135}
  task_54: {agent: agent_5, tick: 161}
  task_55: {agent: agent_8, tick: 340}
  task_56: {agent: agent_8, tick: 546}
  task_57: {agent: agent_2, tick: 546}
  task_58: {agent: agent_5, tick: 58}
  task_59: {agent: agent_6, tick: 541}
  task_60: {agent: agent_0, tick: 634}
  task_61: {agent: agent_3, tick: 141}
  task_62: {agent: agent_1, tick: 322}
  task_63: {agent: agent_1, tick: 125}
  task_64: {agent: agent_2, tick: 627}
  task_65: {agent: agent_2, tick: 135}
  task_66: {agent: agent_1, tick: 277}
  task_67: {agent: agent_7, tick: 496}
  task_68: {agent: agent_9, tick: 88}
  task_69: {agent: agent_8, tick: 239}
  task_70: {agent: agent_5, tick: 195}
  task_71: {agent: agent_0, tick: 207}
  task_72: {agent: agent_7, tick: 26}
  task_73: {agent: agent_0, tick: 534}
  task_74: {agent: agent_4, tick: 79}
  task_75: {agent: agent_4, tick: 119}
  task_76: {agent: agent_5, tick: 375}
  task_77: {agent: agent_5, tick: 133}
  task_78: {agent: agent_2, tick: 501}
  task_79: {agent: agent_8, tick: 273}
  task_80: {agent: agent_8, tick: 91}
  task_81: {agent: agent_8, tick: 28}
  task_82: {agent: agent_3, tick: 280}
  task_83: {agent: agent_6, tick: 609}
  task_84: {agent: agent_2, tick: 883}
  task_85: {agent: agent_9, tick: 369}
  task_86: {agent: agent_5, tick: 631}
  task_87: {agent: agent_0, tick: 367}
  task_88: {agent: agent_2, tick: 185}
  task_89: {agent: agent_5, tick: 525}
  task_90: {agent: agent_3, tick: 209}
  task_91: {agent: agent_9, tick: 240}
  task_92: {agent: agent_0, tick: 788}
  task_93: {agent: agent_4, tick: 371}
  task_94: {agent: agent_2, tick: 731}
  task_95: {agent: agent_8, tick: 129}
  task_96: {agent: agent_7, tick: 730}
  task_97: {agent: agent_1, tick: 801}
  task_98: {agent: agent_3, tick: 336}
  task_99: {agent: agent_5, tick: 598}
wall_time_s: 0.297304927
