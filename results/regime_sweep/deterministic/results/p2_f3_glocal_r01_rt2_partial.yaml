mission: problem_2
approach: glocal
seed: 123001
makespan_ticks: 701
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 239, repaired_by: agents, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_9, tick: 405, repaired_by: agents, cause: injected, kind: partial, capability: camera}
  - {agent: agent_4, tick: 631, repaired_by: agents, cause: injected, kind: partial, capability: camera}
replans: {planner: 0, agents: 3}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_3, tick: 143}
  task_1: {agent: agent_1, tick: 473}
  task_2: {agent: agent_4, tick: 673}
  task_3: {agent: agent_3, tick: 38}
  task_4: {agent: agent_1, tick: 351}
  task_5: {agent: agent_6, tick: 484}
  task_6: {agent: agent_1, tick: 256}
  task_7: {agent: agent_7, tick: 35}
  task_8: {agent: agent_0, tick: 143}
  task_9: {agent: agent_7, tick: 225}
  task_10: {agent: agent_7, tick: 277}
  task_11: {agent: agent_4, tick: 604}
  task_12: {agent: agent_9, tick: 39}
  task_13: {agent: agent_6, tick: 657}
  task_14: {agent: agent_2, tick: 489}
  task_15: {agent: agent_5, tick: 561}
  task_16: {agent: agent_4, tick: 162}
  task_17: {agent: agent_1, tick: 390}
  task_18: {agent: agent_3, tick: 698}
  task_19: {agent: agent_8, tick: 131}
  task_20: {agent: agent_6, tick: 139}
  task_21: {agent: agent_8, tick: 542}
  task_22: {agent: agent_6, tick: 544}
  task_23: {agent: agent_7, tick: 500}
  task_24: {agent: agent_9, tick: 135}
  task_25: {agent: agent_2, tick: 103}
  task_26: {agent: agent_0, tick: 481}
  task_27: {agent: agent_5, tick: 581}
  task_28: {agent: agent_6, tick: 227}
  task_29: {agent: agent_6, tick: 70}
  task_30: {agent: agent_6, tick: 700}
  task_31: {agent: agent_9, tick: 202}
  task_32: {agent: agent_5, tick: 595}
  task_33: {agent: agent_4, tick: 108}
  task_34: {agent: agent_3, tick: 447}
  task_35: {agent: agent_3, tick: 394}
  task_36: {agent: agent_4, tick: 643}
  task_37: {agent: agent_4, tick: 361}
  task_38: {agent: agent_6, tick: 175}
  task_39: {agent: agent_5, tick: 268}
  task_40: {agent: agent_4, tick: 399}
  task_41: {agent: agent_1, tick: 313}
  task_42: {agent: agent_2, tick: 322}
  task_43: {agent: agent_1, tick: 590}
  task_44: {agent: agent_5, tick: 191}
  task_45: {agent: agent_3, tick: 251}
  task_46: {agent: agent_9, tick: 246}
  task_47: {agent: agent_0, tick: 584}
  task_48: {agent: agent_6, tick: 676}
  task_49: {agent: agent_8, tick: 446}
  task_50: {agent: agent_8, tick: 385}
  task_51: {agent: agent_3, tick: 317}
  task_52: {agent: agent_6, tick: 394}
  task_53: {agent: agent_9, tick: 167}
  task_54: {agent: agent_0, tick: 521}
  task_55: {agent: agent_5, tick: 122}
  task_56: {agent: agent_8, tick: 586}
  task_57: {agent: agent_4, tick: 436}
  task_58: {agent: agent_5, tick: 58}
  task_59: {agent: agent_6, tick: 366}
  task_60: {agent: agent_0, tick: 349}
  task_61: {agent: agent_0, tick: 195}
  task_62: {agent: agent_7, tick: 118}
  task_63: {agent: agent_1, tick: 166}
  task_64: {agent: agent_4, tick: 557}
  task_65: {agent: agent_2, tick: 424}
  task_66: {agent: agent_7, tick: 73}
  task_67: {agent: agent_7, tick: 347}
  task_68: {agent: agent_1, tick: 450}
  task_69: {agent: agent_8, tick: 169}
  task_70: {agent: agent_5, tick: 320}
  task_71: {agent: agent_9, tick: 382}
  task_72: {agent: agent_1, tick: 526}
  task_73: {agent: agent_0, tick: 440}
  task_74: {agent: agent_8, tick: 310}
  task_75: {agent: agent_3, tick: 370}
  task_76: {agent: agent_8, tick: 229}
  task_77: {agent: agent_6, tick: 284}
  task_78: {agent: agent_2, tick: 592}
  task_79: {agent: agent_4, tick: 42}
  task_80: {agent: agent_5, tick: 473}
  task_81: {agent: agent_3, tick: 174}
  task_82: {agent: agent_2, tick: 368}
  task_83: {agent: agent_0, tick: 56}
  task_84: {agent: agent_2, tick: 248}
  task_85: {agent: agent_6, tick: 605}
  task_86: {agent: agent_5, tick: 356}
  task_87: {agent: agent_1, tick: 76}
  task_88: {agent: agent_5, tick: 407}
  task_89: {agent: agent_4, tick: 222}
  task_90: {agent: agent_2, tick: 71}
  task_91: {agent: agent_9, tick: 323}
  task_92: {agent: agent_0, tick: 254}
  task_93: {agent: agent_2, tick: 161}
  task_94: {agent: agent_4, tick: 513}
  task_95: {agent: agent_3, tick: 94}
  task_96: {agent: agent_5, tick: 231}
  task_97: {agent: agent_7, tick: 533}
  task_98: {agent: agent_8, tick: 55}
  task_99: {agent: agent_4, tick: 295}
wall_time_s: 0.166457565
