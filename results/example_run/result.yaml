mission: problem_2
approach: glocal
seed: 1
makespan_ticks: 878
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 249, repaired_by: agents, cause: injected, kind: full, tasks: [task_65, task_35, task_75, task_94, task_74, task_64, task_79]}
  - {agent: agent_4, tick: 653, repaired_by: agents, cause: injected, kind: full, tasks: [task_94]}
  - {agent: agent_3, tick: 780, repaired_by: planner, cause: injected, kind: full, tasks: [task_64, task_94]}
replans: {planner: 1, agents: 2}
replan_intervals:
  - {requested_tick: 780, effective_tick: 785}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_4, tick: 442, travel_start_tick: 391, work_start_tick: 416}
  task_1: {agent: agent_9, tick: 387, travel_start_tick: 327, work_start_tick: 373}
  task_2: {agent: agent_6, tick: 583, travel_start_tick: 553, work_start_tick: 569}
  task_3: {agent: agent_5, tick: 44, travel_start_tick: 0, work_start_tick: 14}
  task_4: {agent: agent_1, tick: 520, travel_start_tick: 508, work_start_tick: 513}
  task_5: {agent: agent_2, tick: 343, travel_start_tick: 248, work_start_tick: 293}
  task_6: {agent: agent_1, tick: 391, travel_start_tick: 293, work_start_tick: 343}
  task_7: {agent: agent_1, tick: 576, travel_start_tick: 520, work_start_tick: 558}
  task_8: {agent: agent_9, tick: 590, travel_start_tick: 535, work_start_tick: 541}
  task_9: {agent: agent_1, tick: 293, travel_start_tick: 199, work_start_tick: 260}
  task_10: {agent: agent_7, tick: 392, travel_start_tick: 261, work_start_tick: 356}
  task_11: {agent: agent_3, tick: 738, travel_start_tick: 688, work_start_tick: 700}
  task_12: {agent: agent_0, tick: 386, travel_start_tick: 342, work_start_tick: 352}
  task_13: {agent: agent_6, tick: 631, travel_start_tick: 583, work_start_tick: 615}
  task_14: {agent: agent_6, tick: 152, travel_start_tick: 116, work_start_tick: 124}
  task_15: {agent: agent_8, tick: 264, travel_start_tick: 225, work_start_tick: 235}
  task_16: {agent: agent_5, tick: 88, travel_start_tick: 44, work_start_tick: 49}
  task_17: {agent: agent_1, tick: 508, travel_start_tick: 452, work_start_tick: 473}
  task_18: {agent: agent_9, tick: 327, travel_start_tick: 261, work_start_tick: 269}
  task_19: {agent: agent_8, tick: 68, travel_start_tick: 0, work_start_tick: 11}
  task_20: {agent: agent_0, tick: 537, travel_start_tick: 451, work_start_tick: 483}
  task_21: {agent: agent_8, tick: 442, travel_start_tick: 355, work_start_tick: 397}
  task_22: {agent: agent_6, tick: 553, travel_start_tick: 486, work_start_tick: 501}
  task_23: {agent: agent_7, tick: 556, travel_start_tick: 479, work_start_tick: 503}
  task_24: {agent: agent_7, tick: 261, travel_start_tick: 138, work_start_tick: 207}
  task_25: {agent: agent_2, tick: 103, travel_start_tick: 71, work_start_tick: 82}
  task_26: {agent: agent_9, tick: 39, travel_start_tick: 0, work_start_tick: 5}
  task_27: {agent: agent_8, tick: 319, travel_start_tick: 300, work_start_tick: 313}
  task_28: {agent: agent_4, tick: 261, travel_start_tick: 187, work_start_tick: 219}
  task_29: {agent: agent_0, tick: 594, travel_start_tick: 537, work_start_tick: 551}
  task_30: {agent: agent_6, tick: 674, travel_start_tick: 650, work_start_tick: 658}
  task_31: {agent: agent_7, tick: 479, travel_start_tick: 392, work_start_tick: 463}
  task_32: {agent: agent_8, tick: 591, travel_start_tick: 582, work_start_tick: 586}
  task_33: {agent: agent_3, tick: 67, travel_start_tick: 0, work_start_tick: 15}
  task_34: {agent: agent_3, tick: 655, travel_start_tick: 606, work_start_tick: 617}
  task_35: {agent: agent_3, tick: 554, travel_start_tick: 530, work_start_tick: 538}
  task_36: {agent: agent_3, tick: 688, travel_start_tick: 655, work_start_tick: 661}
  task_37: {agent: agent_3, tick: 367, travel_start_tick: 326, work_start_tick: 346}
  task_38: {agent: agent_6, tick: 116, travel_start_tick: 66, work_start_tick: 84}
  task_39: {agent: agent_3, tick: 294, travel_start_tick: 211, work_start_tick: 264}
  task_40: {agent: agent_2, tick: 417, travel_start_tick: 343, work_start_tick: 390}
  task_41: {agent: agent_7, tick: 28, travel_start_tick: 0, work_start_tick: 14}
  task_42: {agent: agent_2, tick: 182, travel_start_tick: 103, work_start_tick: 122}
  task_43: {agent: agent_7, tick: 138, travel_start_tick: 62, work_start_tick: 99}
  task_44: {agent: agent_3, tick: 326, travel_start_tick: 294, work_start_tick: 304}
  task_45: {agent: agent_6, tick: 51, travel_start_tick: 0, work_start_tick: 2}
  task_46: {agent: agent_0, tick: 89, travel_start_tick: 0, work_start_tick: 69}
  task_47: {agent: agent_0, tick: 451, travel_start_tick: 386, work_start_tick: 402}
  task_48: {agent: agent_6, tick: 650, travel_start_tick: 631, work_start_tick: 645}
  task_49: {agent: agent_4, tick: 599, travel_start_tick: 506, work_start_tick: 552}
  task_50: {agent: agent_8, tick: 355, travel_start_tick: 319, work_start_tick: 335}
  task_51: {agent: agent_0, tick: 163, travel_start_tick: 130, work_start_tick: 153}
  task_52: {agent: agent_9, tick: 80, travel_start_tick: 39, work_start_tick: 62}
  task_53: {agent: agent_6, tick: 486, travel_start_tick: 449, work_start_tick: 474}
  task_54: {agent: agent_0, tick: 342, travel_start_tick: 264, work_start_tick: 320}
  task_55: {agent: agent_4, tick: 123, travel_start_tick: 50, work_start_tick: 75}
  task_56: {agent: agent_8, tick: 487, travel_start_tick: 442, work_start_tick: 453}
  task_57: {agent: agent_2, tick: 513, travel_start_tick: 482, work_start_tick: 488}
  task_58: {agent: agent_4, tick: 187, travel_start_tick: 123, work_start_tick: 139}
  task_59: {agent: agent_2, tick: 482, travel_start_tick: 417, work_start_tick: 424}
  task_60: {agent: agent_6, tick: 449, travel_start_tick: 344, work_start_tick: 408}
  task_61: {agent: agent_9, tick: 535, travel_start_tick: 447, work_start_tick: 489}
  task_62: {agent: agent_7, tick: 62, travel_start_tick: 28, work_start_tick: 42}
  task_63: {agent: agent_8, tick: 225, travel_start_tick: 164, work_start_tick: 181}
  task_64: {agent: agent_6, tick: 850, travel_start_tick: 785, work_start_tick: 812}
  task_65: {agent: agent_6, tick: 344, travel_start_tick: 284, work_start_tick: 318}
  task_66: {agent: agent_1, tick: 452, travel_start_tick: 391, work_start_tick: 427}
  task_67: {agent: agent_1, tick: 199, travel_start_tick: 92, work_start_tick: 183}
  task_68: {agent: agent_0, tick: 130, travel_start_tick: 89, work_start_tick: 98}
  task_69: {agent: agent_5, tick: 121, travel_start_tick: 88, work_start_tick: 104}
  task_70: {agent: agent_6, tick: 66, travel_start_tick: 51, work_start_tick: 56}
  task_71: {agent: agent_8, tick: 582, travel_start_tick: 487, work_start_tick: 540}
  task_72: {agent: agent_0, tick: 206, travel_start_tick: 163, work_start_tick: 192}
  task_73: {agent: agent_3, tick: 426, travel_start_tick: 367, work_start_tick: 375}
  task_74: {agent: agent_3, tick: 606, travel_start_tick: 554, work_start_tick: 559}
  task_75: {agent: agent_3, tick: 530, travel_start_tick: 462, work_start_tick: 499}
  task_76: {agent: agent_4, tick: 50, travel_start_tick: 0, work_start_tick: 6}
  task_77: {agent: agent_3, tick: 129, travel_start_tick: 67, work_start_tick: 79}
  task_78: {agent: agent_2, tick: 589, travel_start_tick: 513, work_start_tick: 532}
  task_79: {agent: agent_3, tick: 462, travel_start_tick: 426, work_start_tick: 448}
  task_80: {agent: agent_4, tick: 391, travel_start_tick: 307, work_start_tick: 335}
  task_81: {agent: agent_0, tick: 264, travel_start_tick: 206, work_start_tick: 251}
  task_82: {agent: agent_4, tick: 506, travel_start_tick: 442, work_start_tick: 465}
  task_83: {agent: agent_8, tick: 164, travel_start_tick: 128, work_start_tick: 155}
  task_84: {agent: agent_6, tick: 284, travel_start_tick: 208, work_start_tick: 234}
  task_85: {agent: agent_9, tick: 261, travel_start_tick: 141, work_start_tick: 206}
  task_86: {agent: agent_4, tick: 307, travel_start_tick: 261, work_start_tick: 279}
  task_87: {agent: agent_9, tick: 141, travel_start_tick: 80, work_start_tick: 99}
  task_88: {agent: agent_5, tick: 216, travel_start_tick: 173, work_start_tick: 183}
  task_89: {agent: agent_6, tick: 208, travel_start_tick: 152, work_start_tick: 164}
  task_90: {agent: agent_2, tick: 71, travel_start_tick: 0, work_start_tick: 12}
  task_91: {agent: agent_9, tick: 447, travel_start_tick: 387, work_start_tick: 389}
  task_92: {agent: agent_8, tick: 300, travel_start_tick: 264, work_start_tick: 265}
  task_93: {agent: agent_2, tick: 248, travel_start_tick: 182, work_start_tick: 227}
  task_94: {agent: agent_2, tick: 877, travel_start_tick: 785, work_start_tick: 841}
  task_95: {agent: agent_5, tick: 173, travel_start_tick: 121, work_start_tick: 154}
  task_96: {agent: agent_1, tick: 92, travel_start_tick: 0, work_start_tick: 57}
  task_97: {agent: agent_7, tick: 589, travel_start_tick: 556, work_start_tick: 567}
  task_98: {agent: agent_8, tick: 128, travel_start_tick: 68, work_start_tick: 87}
  task_99: {agent: agent_3, tick: 211, travel_start_tick: 129, work_start_tick: 157}
wall_time_s: 5.004164668
