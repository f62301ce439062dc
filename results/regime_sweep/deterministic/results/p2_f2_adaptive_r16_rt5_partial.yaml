mission: problem_2
approach: adaptive
seed: 122016
makespan_ticks: 596
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 413, repaired_by: agents, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 491, repaired_by: agents, cause: injected, kind: partial, capability: lidar}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 589}
  task_1: {agent: agent_7, tick: 498}
  task_2: {agent: agent_4, tick: 111}
  task_3: {agent: agent_6, tick: 157}
  task_4: {agent: agent_7, tick: 280}
  task_5: {agent: agent_6, tick: 393}
  task_6: {agent: agent_7, tick: 260}
  task_7: {agent: agent_0, tick: 120}
  task_8: {agent: agent_9, tick: 388}
  task_9: {agent: agent_7, tick: 447}
  task_10: {agent: agent_7, tick: 154}
  task_11: {agent: agent_4, tick: 78}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_4, tick: 353}
  task_14: {agent: agent_3, tick: 429}
  task_15: {agent: agent_8, tick: 110}
  task_16: {agent: agent_5, tick: 56}
  task_17: {agent: agent_1, tick: 343}
  task_18: {agent: agent_6, tick: 516}
  task_19: {agent: agent_5, tick: 379}
  task_20: {agent: agent_0, tick: 595}
  task_21: {agent: agent_4, tick: 407}
  task_22: {agent: agent_6, tick: 452}
  task_23: {agent: agent_1, tick: 117}
  task_24: {agent: agent_1, tick: 561}
  task_25: {agent: agent_4, tick: 516}
  task_26: {agent: agent_9, tick: 83}
  task_27: {agent: agent_4, tick: 488}
  task_28: {agent: agent_6, tick: 72}
  task_29: {agent: agent_0, tick: 179}
  task_30: {agent: agent_3, tick: 96}
  task_31: {agent: agent_1, tick: 40}
  task_32: {agent: agent_8, tick: 135}
  task_33: {agent: agent_6, tick: 259}
  task_34: {agent: agent_8, tick: 575}
  task_35: {agent: agent_8, tick: 343}
  task_36: {agent: agent_4, tick: 153}
  task_37: {agent: agent_0, tick: 512}
  task_38: {agent: agent_6, tick: 113}
  task_39: {agent: agent_2, tick: 590}
  task_40: {agent: agent_6, tick: 199}
  task_41: {agent: agent_0, tick: 91}
  task_42: {agent: agent_2, tick: 333}
  task_43: {agent: agent_0, tick: 52}
  task_44: {agent: agent_3, tick: 567}
  task_45: {agent: agent_9, tick: 180}
  task_46: {agent: agent_8, tick: 315}
  task_47: {agent: agent_0, tick: 466}
  task_48: {agent: agent_3, tick: 72}
  task_49: {agent: agent_3, tick: 180}
  task_50: {agent: agent_3, tick: 215}
  task_51: {agent: agent_0, tick: 289}
  task_52: {agent: agent_0, tick: 316}
  task_53: {agent: agent_8, tick: 451}
  task_54: {agent: agent_1, tick: 405}
  task_55: {agent: agent_4, tick: 235}
  task_56: {agent: agent_8, tick: 514}
  task_57: {agent: agent_6, tick: 300}
  task_58: {agent: agent_5, tick: 127}
  task_59: {agent: agent_5, tick: 188}
  task_60: {agent: agent_0, tick: 265}
  task_61: {agent: agent_9, tick: 440}
  task_62: {agent: agent_7, tick: 340}
  task_63: {agent: agent_7, tick: 92}
  task_64: {agent: agent_2, tick: 108}
  task_65: {agent: agent_2, tick: 436}
  task_66: {agent: agent_5, tick: 314}
  task_67: {agent: agent_1, tick: 268}
  task_68: {agent: agent_9, tick: 583}
  task_69: {agent: agent_4, tick: 285}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_8, tick: 180}
  task_72: {agent: agent_7, tick: 594}
  task_73: {agent: agent_0, tick: 386}
  task_74: {agent: agent_8, tick: 395}
  task_75: {agent: agent_8, tick: 435}
  task_76: {agent: agent_8, tick: 274}
  task_77: {agent: agent_5, tick: 261}
  task_78: {agent: agent_3, tick: 532}
  task_79: {agent: agent_3, tick: 16}
  task_80: {agent: agent_5, tick: 467}
  task_81: {agent: agent_9, tick: 221}
  task_82: {agent: agent_2, tick: 379}
  task_83: {agent: agent_8, tick: 203}
  task_84: {agent: agent_2, tick: 260}
  task_85: {agent: agent_6, tick: 579}
  task_86: {agent: agent_3, tick: 375}
  task_87: {agent: agent_7, tick: 567}
  task_88: {agent: agent_5, tick: 510}
  task_89: {agent: agent_2, tick: 505}
  task_90: {agent: agent_4, tick: 587}
  task_91: {agent: agent_9, tick: 540}
  task_92: {agent: agent_9, tick: 310}
  task_93: {agent: agent_4, tick: 450}
  task_94: {agent: agent_2, tick: 151}
  task_95: {agent: agent_5, tick: 540}
  task_96: {agent: agent_1, tick: 460}
  task_97: {agent: agent_1, tick: 150}
  task_98: {agent: agent_8, tick: 55}
  task_99: {agent: agent_3, tick: 342}
wall_time_s: 0.117867992
