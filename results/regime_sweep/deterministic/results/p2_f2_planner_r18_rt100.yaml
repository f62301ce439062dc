mission: problem_2
approach: planner
seed: 122018
makespan_ticks: 988
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 237, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 586, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 581}
  task_1: {agent: agent_7, tick: 959}
  task_2: {agent: agent_3, tick: 195}
  task_3: {agent: agent_6, tick: 377}
  task_4: {agent: agent_9, tick: 58}
  task_5: {agent: agent_2, tick: 961}
  task_6: {agent: agent_1, tick: 428}
  task_7: {agent: agent_7, tick: 127}
  task_8: {agent: agent_0, tick: 494}
  task_9: {agent: agent_1, tick: 511}
  task_10: {agent: agent_1, tick: 826}
  task_11: {agent: agent_5, tick: 531}
  task_12: {agent: agent_0, tick: 104}
  task_13: {agent: agent_3, tick: 64}
  task_14: {agent: agent_4, tick: 713}
  task_15: {agent: agent_3, tick: 535}
  task_16: {agent: agent_5, tick: 887}
  task_17: {agent: agent_7, tick: 769}
  task_18: {agent: agent_4, tick: 867}
  task_19: {agent: agent_8, tick: 486}
  task_20: {agent: agent_4, tick: 571}
  task_21: {agent: agent_3, tick: 118}
  task_22: {agent: agent_4, tick: 925}
  task_23: {agent: agent_7, tick: 568}
  task_24: {agent: agent_7, tick: 495}
  task_25: {agent: agent_6, tick: 869}
  task_26: {agent: agent_0, tick: 199}
  task_27: {agent: agent_3, tick: 417}
  task_28: {agent: agent_6, tick: 61}
  task_29: {agent: agent_8, tick: 421}
  task_30: {agent: agent_5, tick: 93}
  task_31: {agent: agent_0, tick: 584}
  task_32: {agent: agent_5, tick: 399}
  task_33: {agent: agent_2, tick: 856}
  task_34: {agent: agent_8, tick: 196}
  task_35: {agent: agent_5, tick: 804}
  task_36: {agent: agent_4, tick: 806}
  task_37: {agent: agent_4, tick: 370}
  task_38: {agent: agent_2, tick: 561}
  task_39: {agent: agent_2, tick: 774}
  task_40: {agent: agent_2, tick: 505}
  task_41: {agent: agent_7, tick: 99}
  task_42: {agent: agent_2, tick: 157}
  task_43: {agent: agent_7, tick: 59}
  task_44: {agent: agent_4, tick: 412}
  task_45: {agent: agent_3, tick: 986}
  task_46: {agent: agent_7, tick: 409}
  task_47: {agent: agent_4, tick: 485}
  task_48: {agent: agent_0, tick: 540}
  task_49: {agent: agent_8, tick: 987}
  task_50: {agent: agent_5, tick: 438}
  task_51: {agent: agent_6, tick: 177}
  task_52: {agent: agent_6, tick: 204}
  task_53: {agent: agent_6, tick: 516}
  task_54: {agent: agent_0, tick: 59}
  task_55: {agent: agent_8, tick: 130}
  task_56: {agent: agent_3, tick: 162}
  task_57: {agent: agent_6, tick: 767}
  task_58: {agent: agent_4, tick: 238}
  task_59: {agent: agent_6, tick: 150}
  task_60: {agent: agent_0, tick: 383}
  task_61: {agent: agent_8, tick: 929}
  task_62: {agent: agent_1, tick: 142}
  task_63: {agent: agent_7, tick: 908}
  task_64: {agent: agent_5, tick: 160}
  task_65: {agent: agent_5, tick: 953}
  task_66: {agent: agent_7, tick: 815}
  task_67: {agent: agent_7, tick: 178}
  task_68: {agent: agent_9, tick: 114}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_3, tick: 932}
  task_71: {agent: agent_6, tick: 929}
  task_72: {agent: agent_1, tick: 715}
  task_73: {agent: agent_6, tick: 736}
  task_74: {agent: agent_5, tick: 214}
  task_75: {agent: agent_5, tick: 724}
  task_76: {agent: agent_4, tick: 140}
  task_77: {agent: agent_6, tick: 444}
  task_78: {agent: agent_2, tick: 450}
  task_79: {agent: agent_4, tick: 177}
  task_80: {agent: agent_3, tick: 887}
  task_81: {agent: agent_3, tick: 776}
  task_82: {agent: agent_3, tick: 495}
  task_83: {agent: agent_3, tick: 440}
  task_84: {agent: agent_4, tick: 73}
  task_85: {agent: agent_4, tick: 986}
  task_86: {agent: agent_8, tick: 800}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_3, tick: 820}
  task_89: {agent: agent_2, tick: 237}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 183}
  task_92: {agent: agent_6, tick: 986}
  task_93: {agent: agent_5, tick: 64}
  task_94: {agent: agent_5, tick: 578}
  task_95: {agent: agent_5, tick: 983}
  task_96: {agent: agent_0, tick: 150}
  task_97: {agent: agent_5, tick: 765}
  task_98: {agent: agent_8, tick: 547}
  task_99: {agent: agent_8, tick: 767}
wall_time_s: 0.325421573
