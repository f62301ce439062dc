mission: problem_1
approach: adaptive
seed: 112022
makespan_ticks: 445
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 116, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 231, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 1, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_6, tick: 300}
  task_1: {agent: agent_6, tick: 250}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_4, tick: 259}
  task_4: {agent: agent_1, tick: 209}
  task_5: {agent: agent_6, tick: 165}
  task_6: {agent: agent_2, tick: 43}
  task_7: {agent: agent_1, tick: 171}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 157}
  task_10: {agent: agent_2, tick: 92}
  task_11: {agent: agent_8, tick: 284}
  task_12: {agent: agent_5, tick: 179}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_3, tick: 197}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_3, tick: 343}
  task_17: {agent: agent_0, tick: 352}
  task_18: {agent: agent_8, tick: 204}
  task_19: {agent: agent_7, tick: 248}
  task_20: {agent: agent_0, tick: 100}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_3, tick: 297}
  task_23: {agent: agent_1, tick: 264}
  task_24: {agent: agent_7, tick: 176}
  task_25: {agent: agent_3, tick: 226}
  task_26: {agent: agent_4, tick: 396}
  task_27: {agent: agent_5, tick: 315}
  task_28: {agent: agent_4, tick: 156}
  task_29: {agent: agent_1, tick: 333}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_3, tick: 86}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 444}
  task_34: {agent: agent_5, tick: 352}
  task_35: {agent: agent_5, tick: 213}
  task_36: {agent: agent_3, tick: 153}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_6, tick: 221}
  task_39: {agent: agent_0, tick: 190}
  task_40: {agent: agent_0, tick: 268}
  task_41: {agent: agent_3, tick: 55}
  task_42: {agent: agent_6, tick: 351}
  task_43: {agent: agent_7, tick: 338}
  task_44: {agent: agent_8, tick: 113}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_6, tick: 84}
  task_47: {agent: agent_6, tick: 399}
  task_48: {agent: agent_4, tick: 334}
  task_49: {agent: agent_8, tick: 261}
wall_time_s: 0.262816906
