mission: problem_2
approach: adaptive
seed: 122007
makespan_ticks: 685
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 312, repaired_by: agents, cause: injected, kind: partial, capability: camera}
  - {agent: agent_5, tick: 549, repaired_by: agents, cause: injected, kind: partial, capability: gripper}
replans: {planner: 0, agents: 2}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_8, tick: 292}
  task_1: {agent: agent_0, tick: 621}
  task_2: {agent: agent_5, tick: 113}
  task_3: {agent: agent_3, tick: 436}
  task_4: {agent: agent_7, tick: 135}
  task_5: {agent: agent_6, tick: 219}
  task_6: {agent: agent_1, tick: 255}
  task_7: {agent: agent_7, tick: 191}
  task_8: {agent: agent_0, tick: 504}
  task_9: {agent: agent_1, tick: 97}
  task_10: {agent: agent_1, tick: 149}
  task_11: {agent: agent_8, tick: 468}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_0, tick: 659}
  task_14: {agent: agent_6, tick: 610}
  task_15: {agent: agent_8, tick: 356}
  task_16: {agent: agent_4, tick: 138}
  task_17: {agent: agent_7, tick: 552}
  task_18: {agent: agent_4, tick: 684}
  task_19: {agent: agent_8, tick: 131}
  task_20: {agent: agent_0, tick: 196}
  task_21: {agent: agent_8, tick: 618}
  task_22: {agent: agent_6, tick: 161}
  task_23: {agent: agent_7, tick: 335}
  task_24: {agent: agent_7, tick: 409}
  task_25: {agent: agent_2, tick: 573}
  task_26: {agent: agent_9, tick: 83}
  task_27: {agent: agent_3, tick: 567}
  task_28: {agent: agent_5, tick: 401}
  task_29: {agent: agent_0, tick: 303}
  task_30: {agent: agent_4, tick: 241}
  task_31: {agent: agent_1, tick: 615}
  task_32: {agent: agent_3, tick: 551}
  task_33: {agent: agent_5, tick: 522}
  task_34: {agent: agent_5, tick: 79}
  task_35: {agent: agent_3, tick: 325}
  task_36: {agent: agent_8, tick: 507}
  task_37: {agent: agent_9, tick: 452}
  task_38: {agent: agent_2, tick: 199}
  task_39: {agent: agent_3, tick: 243}
  task_40: {agent: agent_6, tick: 452}
  task_41: {agent: agent_9, tick: 305}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_1, tick: 468}
  task_44: {agent: agent_3, tick: 203}
  task_45: {agent: agent_0, tick: 59}
  task_46: {agent: agent_9, tick: 171}
  task_47: {agent: agent_9, tick: 406}
  task_48: {agent: agent_4, tick: 254}
  task_49: {agent: agent_3, tick: 639}
  task_50: {agent: agent_3, tick: 673}
  task_51: {agent: agent_3, tick: 384}
  task_52: {agent: agent_9, tick: 124}
  task_53: {agent: agent_3, tick: 348}
  task_54: {agent: agent_7, tick: 478}
  task_55: {agent: agent_4, tick: 344}
  task_56: {agent: agent_8, tick: 563}
  task_57: {agent: agent_6, tick: 490}
  task_58: {agent: agent_5, tick: 261}
  task_59: {agent: agent_6, tick: 419}
  task_60: {agent: agent_4, tick: 590}
  task_61: {agent: agent_0, tick: 449}
  task_62: {agent: agent_8, tick: 263}
  task_63: {agent: agent_7, tick: 92}
  task_64: {agent: agent_6, tick: 275}
  task_65: {agent: agent_2, tick: 457}
  task_66: {agent: agent_0, tick: 256}
  task_67: {agent: agent_1, tick: 377}
  task_68: {agent: agent_7, tick: 612}
  task_69: {agent: agent_4, tick: 83}
  task_70: {agent: agent_6, tick: 16}
  task_71: {agent: agent_9, tick: 249}
  task_72: {agent: agent_0, tick: 215}
  task_73: {agent: agent_9, tick: 510}
  task_74: {agent: agent_3, tick: 83}
  task_75: {agent: agent_3, tick: 123}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_5, tick: 459}
  task_78: {agent: agent_2, tick: 303}
  task_79: {agent: agent_5, tick: 550}
  task_80: {agent: agent_8, tick: 218}
  task_81: {agent: agent_0, tick: 100}
  task_82: {agent: agent_2, tick: 529}
  task_83: {agent: agent_3, tick: 536}
  task_84: {agent: agent_3, tick: 521}
  task_85: {agent: agent_9, tick: 626}
  task_86: {agent: agent_4, tick: 488}
  task_87: {agent: agent_1, tick: 311}
  task_88: {agent: agent_2, tick: 415}
  task_89: {agent: agent_2, tick: 155}
  task_90: {agent: agent_2, tick: 643}
  task_91: {agent: agent_0, tick: 604}
  task_92: {agent: agent_0, tick: 379}
  task_93: {agent: agent_4, tick: 212}
  task_94: {agent: agent_5, tick: 175}
  task_95: {agent: agent_5, tick: 614}
  task_96: {agent: agent_5, tick: 328}
  task_97: {agent: agent_1, tick: 582}
  task_98: {agent: agent_8, tick: 55}
  task_99: {agent: agent_4, tick: 456}
wall_time_s: 0.19123769
