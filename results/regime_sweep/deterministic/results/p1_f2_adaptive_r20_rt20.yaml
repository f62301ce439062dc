mission: problem_1
approach: adaptive
seed: 112020
makespan_ticks: 446
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 85, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_3, tick: 247, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 1, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 368}
  task_1: {agent: agent_1, tick: 148}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_1, tick: 362}
  task_4: {agent: agent_2, tick: 199}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_4, tick: 307}
  task_8: {agent: agent_6, tick: 183}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_5, tick: 204}
  task_11: {agent: agent_7, tick: 210}
  task_12: {agent: agent_6, tick: 231}
  task_13: {agent: agent_4, tick: 360}
  task_14: {agent: agent_8, tick: 331}
  task_15: {agent: agent_7, tick: 325}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_2, tick: 367}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_6, tick: 301}
  task_20: {agent: agent_0, tick: 322}
  task_21: {agent: agent_2, tick: 152}
  task_22: {agent: agent_5, tick: 264}
  task_23: {agent: agent_2, tick: 383}
  task_24: {agent: agent_8, tick: 269}
  task_25: {agent: agent_8, tick: 361}
  task_26: {agent: agent_4, tick: 160}
  task_27: {agent: agent_5, tick: 362}
  task_28: {agent: agent_2, tick: 445}
  task_29: {agent: agent_0, tick: 140}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_5, tick: 395}
  task_32: {agent: agent_0, tick: 84}
  task_33: {agent: agent_3, tick: 196}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 240}
  task_38: {agent: agent_1, tick: 211}
  task_39: {agent: agent_6, tick: 354}
  task_40: {agent: agent_2, tick: 241}
  task_41: {agent: agent_2, tick: 316}
  task_42: {agent: agent_0, tick: 250}
  task_43: {agent: agent_7, tick: 156}
  task_44: {agent: agent_7, tick: 358}
  task_45: {agent: agent_8, tick: 201}
  task_46: {agent: agent_8, tick: 123}
  task_47: {agent: agent_0, tick: 190}
  task_48: {agent: agent_1, tick: 284}
  task_49: {agent: agent_7, tick: 243}
wall_time_s: 0.319480115
