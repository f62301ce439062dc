mission: problem_1
approach: planner
seed: 112020
makespan_ticks: 407
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 85, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_3, tick: 229, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 282}
  task_1: {agent: agent_1, tick: 130}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_1, tick: 309}
  task_4: {agent: agent_2, tick: 181}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_4, tick: 258}
  task_8: {agent: agent_6, tick: 165}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_5, tick: 186}
  task_11: {agent: agent_7, tick: 180}
  task_12: {agent: agent_6, tick: 213}
  task_13: {agent: agent_5, tick: 289}
  task_14: {agent: agent_5, tick: 320}
  task_15: {agent: agent_7, tick: 295}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_6, tick: 406}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_7, tick: 401}
  task_20: {agent: agent_0, tick: 349}
  task_21: {agent: agent_2, tick: 134}
  task_22: {agent: agent_5, tick: 246}
  task_23: {agent: agent_4, tick: 374}
  task_24: {agent: agent_8, tick: 251}
  task_25: {agent: agent_5, tick: 349}
  task_26: {agent: agent_4, tick: 112}
  task_27: {agent: agent_2, tick: 294}
  task_28: {agent: agent_4, tick: 335}
  task_29: {agent: agent_0, tick: 122}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_8, tick: 382}
  task_32: {agent: agent_0, tick: 84}
  task_33: {agent: agent_3, tick: 178}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 191}
  task_38: {agent: agent_1, tick: 193}
  task_39: {agent: agent_0, tick: 403}
  task_40: {agent: agent_2, tick: 223}
  task_41: {agent: agent_6, tick: 355}
  task_42: {agent: agent_2, tick: 406}
  task_43: {agent: agent_7, tick: 127}
  task_44: {agent: agent_8, tick: 318}
  task_45: {agent: agent_8, tick: 183}
  task_46: {agent: agent_8, tick: 105}
  task_47: {agent: agent_0, tick: 172}
  task_48: {agent: agent_1, tick: 384}
  task_49: {agent: agent_7, tick: 214}
wall_time_s: 0.463495107
