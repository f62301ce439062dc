mission: problem_2
approach: planner
seed: 122018
makespan_ticks: 875
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 237, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_0, tick: 574, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 540}
  task_1: {agent: agent_7, tick: 398}
  task_2: {agent: agent_3, tick: 195}
  task_3: {agent: agent_2, tick: 530}
  task_4: {agent: agent_9, tick: 58}
  task_5: {agent: agent_6, tick: 791}
  task_6: {agent: agent_7, tick: 847}
  task_7: {agent: agent_7, tick: 127}
  task_8: {agent: agent_0, tick: 871}
  task_9: {agent: agent_1, tick: 734}
  task_10: {agent: agent_1, tick: 546}
  task_11: {agent: agent_4, tick: 459}
  task_12: {agent: agent_0, tick: 104}
  task_13: {agent: agent_3, tick: 64}
  task_14: {agent: agent_2, tick: 564}
  task_15: {agent: agent_5, tick: 522}
  task_16: {agent: agent_4, tick: 860}
  task_17: {agent: agent_7, tick: 783}
  task_18: {agent: agent_6, tick: 858}
  task_19: {agent: agent_5, tick: 800}
  task_20: {agent: agent_9, tick: 403}
  task_21: {agent: agent_3, tick: 118}
  task_22: {agent: agent_6, tick: 733}
  task_23: {agent: agent_1, tick: 399}
  task_24: {agent: agent_7, tick: 501}
  task_25: {agent: agent_5, tick: 437}
  task_26: {agent: agent_0, tick: 199}
  task_27: {agent: agent_5, tick: 408}
  task_28: {agent: agent_6, tick: 61}
  task_29: {agent: agent_0, tick: 755}
  task_30: {agent: agent_5, tick: 93}
  task_31: {agent: agent_1, tick: 439}
  task_32: {agent: agent_4, tick: 730}
  task_33: {agent: agent_3, tick: 819}
  task_34: {agent: agent_8, tick: 196}
  task_35: {agent: agent_4, tick: 569}
  task_36: {agent: agent_4, tick: 498}
  task_37: {agent: agent_6, tick: 387}
  task_38: {agent: agent_2, tick: 487}
  task_39: {agent: agent_2, tick: 874}
  task_40: {agent: agent_2, tick: 772}
  task_41: {agent: agent_7, tick: 99}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_7, tick: 59}
  task_44: {agent: agent_3, tick: 867}
  task_45: {agent: agent_3, tick: 482}
  task_46: {agent: agent_7, tick: 715}
  task_47: {agent: agent_9, tick: 484}
  task_48: {agent: agent_9, tick: 745}
  task_49: {agent: agent_8, tick: 445}
  task_50: {agent: agent_8, tick: 384}
  task_51: {agent: agent_6, tick: 177}
  task_52: {agent: agent_6, tick: 204}
  task_53: {agent: agent_9, tick: 700}
  task_54: {agent: agent_0, tick: 59}
  task_55: {agent: agent_8, tick: 130}
  task_56: {agent: agent_3, tick: 162}
  task_57: {agent: agent_2, tick: 809}
  task_58: {agent: agent_4, tick: 238}
  task_59: {agent: agent_6, tick: 150}
  task_60: {agent: agent_0, tick: 383}
  task_61: {agent: agent_0, tick: 513}
  task_62: {agent: agent_1, tick: 142}
  task_63: {agent: agent_5, tick: 483}
  task_64: {agent: agent_5, tick: 160}
  task_65: {agent: agent_5, tick: 730}
  task_66: {agent: agent_5, tick: 833}
  task_67: {agent: agent_7, tick: 178}
  task_68: {agent: agent_9, tick: 114}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_2, tick: 437}
  task_71: {agent: agent_4, tick: 775}
  task_72: {agent: agent_5, tick: 863}
  task_73: {agent: agent_6, tick: 445}
  task_74: {agent: agent_5, tick: 214}
  task_75: {agent: agent_4, tick: 545}
  task_76: {agent: agent_4, tick: 140}
  task_77: {agent: agent_2, tick: 727}
  task_78: {agent: agent_6, tick: 517}
  task_79: {agent: agent_4, tick: 177}
  task_80: {agent: agent_8, tick: 835}
  task_81: {agent: agent_8, tick: 773}
  task_82: {agent: agent_5, tick: 575}
  task_83: {agent: agent_0, tick: 434}
  task_84: {agent: agent_4, tick: 73}
  task_85: {agent: agent_9, tick: 850}
  task_86: {agent: agent_3, tick: 730}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_2, tick: 403}
  task_89: {agent: agent_2, tick: 237}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 183}
  task_92: {agent: agent_0, tick: 572}
  task_93: {agent: agent_5, tick: 64}
  task_94: {agent: agent_4, tick: 411}
  task_95: {agent: agent_8, tick: 873}
  task_96: {agent: agent_0, tick: 150}
  task_97: {agent: agent_7, tick: 553}
  task_98: {agent: agent_8, tick: 734}
  task_99: {agent: agent_3, tick: 544}
wall_time_s: 0.345582938
