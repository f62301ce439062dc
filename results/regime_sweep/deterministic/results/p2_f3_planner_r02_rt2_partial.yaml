mission: problem_2
approach: planner
seed: 123002
makespan_ticks: 809
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 176, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_3, tick: 535, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_8, tick: 672, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 100, completed: 100, executions: 100}
completions:
  task_0: {agent: agent_5, tick: 591}
  task_1: {agent: agent_7, tick: 463}
  task_2: {agent: agent_3, tick: 757}
  task_3: {agent: agent_6, tick: 513}
  task_4: {agent: agent_1, tick: 596}
  task_5: {agent: agent_6, tick: 659}
  task_6: {agent: agent_7, tick: 268}
  task_7: {agent: agent_1, tick: 441}
  task_8: {agent: agent_0, tick: 180}
  task_9: {agent: agent_7, tick: 412}
  task_10: {agent: agent_7, tick: 546}
  task_11: {agent: agent_5, tick: 307}
  task_12: {agent: agent_4, tick: 368}
  task_13: {agent: agent_4, tick: 260}
  task_14: {agent: agent_2, tick: 194}
  task_15: {agent: agent_4, tick: 119}
  task_16: {agent: agent_5, tick: 516}
  task_17: {agent: agent_1, tick: 166}
  task_18: {agent: agent_0, tick: 322}
  task_19: {agent: agent_8, tick: 68}
  task_20: {agent: agent_6, tick: 334}
  task_21: {agent: agent_5, tick: 409}
  task_22: {agent: agent_0, tick: 380}
  task_23: {agent: agent_9, tick: 463}
  task_24: {agent: agent_1, tick: 702}
  task_25: {agent: agent_6, tick: 95}
  task_26: {agent: agent_3, tick: 148}
  task_27: {agent: agent_4, tick: 139}
  task_28: {agent: agent_2, tick: 466}
  task_29: {agent: agent_8, tick: 422}
  task_30: {agent: agent_4, tick: 229}
  task_31: {agent: agent_1, tick: 267}
  task_32: {agent: agent_3, tick: 509}
  task_33: {agent: agent_6, tick: 408}
  task_34: {agent: agent_4, tick: 801}
  task_35: {agent: agent_8, tick: 630}
  task_36: {agent: agent_3, tick: 346}
  task_37: {agent: agent_3, tick: 108}
  task_38: {agent: agent_2, tick: 414}
  task_39: {agent: agent_4, tick: 444}
  task_40: {agent: agent_3, tick: 37}
  task_41: {agent: agent_1, tick: 412}
  task_42: {agent: agent_2, tick: 75}
  task_43: {agent: agent_9, tick: 241}
  task_44: {agent: agent_4, tick: 405}
  task_45: {agent: agent_9, tick: 148}
  task_46: {agent: agent_1, tick: 227}
  task_47: {agent: agent_9, tick: 69}
  task_48: {agent: agent_4, tick: 205}
  task_49: {agent: agent_5, tick: 707}
  task_50: {agent: agent_4, tick: 174}
  task_51: {agent: agent_6, tick: 460}
  task_52: {agent: agent_6, tick: 442}
  task_53: {agent: agent_0, tick: 752}
  task_54: {agent: agent_7, tick: 53}
  task_55: {agent: agent_4, tick: 611}
  task_56: {agent: agent_5, tick: 354}
  task_57: {agent: agent_3, tick: 75}
  task_58: {agent: agent_5, tick: 143}
  task_59: {agent: agent_5, tick: 92}
  task_60: {agent: agent_3, tick: 468}
  task_61: {agent: agent_0, tick: 126}
  task_62: {agent: agent_7, tick: 635}
  task_63: {agent: agent_9, tick: 659}
  task_64: {agent: agent_5, tick: 260}
  task_65: {agent: agent_6, tick: 804}
  task_66: {agent: agent_9, tick: 566}
  task_67: {agent: agent_9, tick: 310}
  task_68: {agent: agent_1, tick: 54}
  task_69: {agent: agent_8, tick: 453}
  task_70: {agent: agent_2, tick: 290}
  task_71: {agent: agent_0, tick: 550}
  task_72: {agent: agent_7, tick: 307}
  task_73: {agent: agent_3, tick: 650}
  task_74: {agent: agent_3, tick: 410}
  task_75: {agent: agent_8, tick: 606}
  task_76: {agent: agent_4, tick: 50}
  task_77: {agent: agent_2, tick: 259}
  task_78: {agent: agent_4, tick: 524}
  task_79: {agent: agent_5, tick: 20}
  task_80: {agent: agent_8, tick: 266}
  task_81: {agent: agent_8, tick: 285}
  task_82: {agent: agent_2, tick: 121}
  task_83: {agent: agent_0, tick: 629}
  task_84: {agent: agent_2, tick: 642}
  task_85: {agent: agent_3, tick: 309}
  task_86: {agent: agent_8, tick: 173}
  task_87: {agent: agent_1, tick: 121}
  task_88: {agent: agent_2, tick: 347}
  task_89: {agent: agent_6, tick: 270}
  task_90: {agent: agent_6, tick: 165}
  task_91: {agent: agent_0, tick: 490}
  task_92: {agent: agent_0, tick: 606}
  task_93: {agent: agent_2, tick: 555}
  task_94: {agent: agent_6, tick: 597}
  task_95: {agent: agent_5, tick: 808}
  task_96: {agent: agent_7, tick: 109}
  task_97: {agent: agent_1, tick: 307}
  task_98: {agent: agent_8, tick: 352}
  task_99: {agent: agent_8, tick: 140}
wall_time_s: 0.422924638
