mission: problem_2
approach: planner
seed: 122008
makespan_ticks: 740
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 167, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_6, tick: 433, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 345}
  task_1: {agent: agent_7, tick: 689}
  task_2: {agent: agent_2, tick: 739}
  task_3: {agent: agent_4, tick: 507}
  task_4: {agent: agent_1, tick: 46}
  task_5: {agent: agent_2, tick: 703}
  task_6: {agent: agent_0, tick: 251}
  task_7: {agent: agent_7, tick: 384}
  task_8: {agent: agent_9, tick: 625}
  task_9: {agent: agent_1, tick: 341}
  task_10: {agent: agent_1, tick: 393}
  task_11: {agent: agent_3, tick: 241}
  task_12: {agent: agent_6, tick: 220}
  task_13: {agent: agent_9, tick: 237}
  task_14: {agent: agent_6, tick: 278}
  task_15: {agent: agent_8, tick: 409}
  task_16: {agent: agent_5, tick: 106}
  task_17: {agent: agent_7, tick: 505}
  task_18: {agent: agent_4, tick: 725}
  task_19: {agent: agent_5, tick: 737}
  task_20: {agent: agent_6, tick: 337}
  task_21: {agent: agent_3, tick: 343}
  task_22: {agent: agent_0, tick: 712}
  task_23: {agent: agent_0, tick: 427}
  task_24: {agent: agent_7, tick: 115}
  task_25: {agent: agent_2, tick: 30}
  task_26: {agent: agent_0, tick: 545}
  task_27: {agent: agent_4, tick: 74}
  task_28: {agent: agent_6, tick: 494}
  task_29: {agent: agent_0, tick: 127}
  task_30: {agent: agent_2, tick: 118}
  task_31: {agent: agent_0, tick: 350}
  task_32: {agent: agent_4, tick: 146}
  task_33: {agent: agent_6, tick: 155}
  task_34: {agent: agent_3, tick: 624}
  task_35: {agent: agent_3, tick: 391}
  task_36: {agent: agent_3, tick: 581}
  task_37: {agent: agent_0, tick: 573}
  task_38: {agent: agent_5, tick: 58}
  task_39: {agent: agent_3, tick: 732}
  task_40: {agent: agent_4, tick: 550}
  task_41: {agent: agent_7, tick: 546}
  task_42: {agent: agent_2, tick: 351}
  task_43: {agent: agent_7, tick: 347}
  task_44: {agent: agent_4, tick: 311}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_7, tick: 626}
  task_47: {agent: agent_6, tick: 78}
  task_48: {agent: agent_9, tick: 256}
  task_49: {agent: agent_5, tick: 335}
  task_50: {agent: agent_4, tick: 52}
  task_51: {agent: agent_9, tick: 380}
  task_52: {agent: agent_4, tick: 250}
  task_53: {agent: agent_4, tick: 652}
  task_54: {agent: agent_1, tick: 551}
  task_55: {agent: agent_4, tick: 618}
  task_56: {agent: agent_3, tick: 288}
  task_57: {agent: agent_5, tick: 559}
  task_58: {agent: agent_5, tick: 614}
  task_59: {agent: agent_2, tick: 565}
  task_60: {agent: agent_0, tick: 304}
  task_61: {agent: agent_9, tick: 676}
  task_62: {agent: agent_7, tick: 271}
  task_63: {agent: agent_1, tick: 277}
  task_64: {agent: agent_2, tick: 224}
  task_65: {agent: agent_5, tick: 212}
  task_66: {agent: agent_1, tick: 121}
  task_67: {agent: agent_1, tick: 202}
  task_68: {agent: agent_7, tick: 666}
  task_69: {agent: agent_8, tick: 49}
  task_70: {agent: agent_6, tick: 518}
  task_71: {agent: agent_9, tick: 325}
  task_72: {agent: agent_1, tick: 80}
  task_73: {agent: agent_3, tick: 74}
  task_74: {agent: agent_3, tick: 537}
  task_75: {agent: agent_3, tick: 144}
  task_76: {agent: agent_8, tick: 109}
  task_77: {agent: agent_6, tick: 402}
  task_78: {agent: agent_4, tick: 381}
  task_79: {agent: agent_5, tick: 641}
  task_80: {agent: agent_8, tick: 590}
  task_81: {agent: agent_8, tick: 527}
  task_82: {agent: agent_2, tick: 397}
  task_83: {agent: agent_8, tick: 144}
  task_84: {agent: agent_6, tick: 727}
  task_85: {agent: agent_9, tick: 127}
  task_86: {agent: agent_8, tick: 730}
  task_87: {agent: agent_1, tick: 626}
  task_88: {agent: agent_6, tick: 575}
  task_89: {agent: agent_6, tick: 652}
  task_90: {agent: agent_5, tick: 413}
  task_91: {agent: agent_9, tick: 533}
  task_92: {agent: agent_4, tick: 122}
  task_93: {agent: agent_2, tick: 89}
  task_94: {agent: agent_2, tick: 641}
  task_95: {agent: agent_8, tick: 225}
  task_96: {agent: agent_1, tick: 711}
  task_97: {agent: agent_0, tick: 656}
  task_98: {agent: agent_8, tick: 663}
  task_99: {agent: agent_8, tick: 288}
wall_time_s: 0.409807484
