mission: problem_1
approach: planner
seed: 113013
makespan_ticks: 659
tick_s: 1.0
failures:
  - {agent: agent_7, tick: 126, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_5, tick: 249, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 383, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 589}
  task_1: {agent: agent_6, tick: 27}
  task_2: {agent: agent_9, tick: 641}
  task_3: {agent: agent_4, tick: 628}
  task_4: {agent: agent_6, tick: 64}
  task_5: {agent: agent_0, tick: 228}
  task_6: {agent: agent_5, tick: 233}
  task_7: {agent: agent_4, tick: 381}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_6, tick: 658}
  task_11: {agent: agent_6, tick: 106}
  task_12: {agent: agent_5, tick: 125}
  task_13: {agent: agent_2, tick: 641}
  task_14: {agent: agent_6, tick: 578}
  task_15: {agent: agent_8, tick: 116}
  task_16: {agent: agent_6, tick: 527}
  task_17: {agent: agent_9, tick: 580}
  task_18: {agent: agent_3, tick: 529}
  task_19: {agent: agent_7, tick: 110}
  task_20: {agent: agent_0, tick: 656}
  task_21: {agent: agent_3, tick: 233}
  task_22: {agent: agent_6, tick: 636}
  task_23: {agent: agent_4, tick: 95}
  task_24: {agent: agent_3, tick: 654}
  task_25: {agent: agent_8, tick: 656}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_3, tick: 550}
  task_30: {agent: agent_0, tick: 331}
  task_31: {agent: agent_8, tick: 575}
  task_32: {agent: agent_9, tick: 233}
  task_33: {agent: agent_2, tick: 349}
  task_34: {agent: agent_2, tick: 567}
  task_35: {agent: agent_2, tick: 102}
  task_36: {agent: agent_1, tick: 114}
  task_37: {agent: agent_1, tick: 75}
  task_38: {agent: agent_4, tick: 540}
  task_39: {agent: agent_0, tick: 529}
  task_40: {agent: agent_9, tick: 497}
  task_41: {agent: agent_2, tick: 525}
  task_42: {agent: agent_9, tick: 66}
  task_43: {agent: agent_8, tick: 244}
  task_44: {agent: agent_6, tick: 370}
  task_45: {agent: agent_8, tick: 379}
  task_46: {agent: agent_3, tick: 325}
  task_47: {agent: agent_0, tick: 120}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_8, tick: 531}
wall_time_s: 0.325782007
