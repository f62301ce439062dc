mission: problem_1
approach: planner
seed: 112026
makespan_ticks: 535
tick_s: 1.0
failures:
  - {agent: agent_1, tick: 85, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 304, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 85}
  task_1: {agent: agent_4, tick: 437}
  task_2: {agent: agent_2, tick: 60}
  task_3: {agent: agent_0, tick: 222}
  task_4: {agent: agent_2, tick: 41}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_3, tick: 455}
  task_7: {agent: agent_0, tick: 528}
  task_8: {agent: agent_3, tick: 223}
  task_9: {agent: agent_8, tick: 201}
  task_10: {agent: agent_2, tick: 199}
  task_11: {agent: agent_8, tick: 415}
  task_12: {agent: agent_2, tick: 433}
  task_13: {agent: agent_4, tick: 269}
  task_14: {agent: agent_7, tick: 183}
  task_15: {agent: agent_8, tick: 282}
  task_16: {agent: agent_7, tick: 71}
  task_17: {agent: agent_9, tick: 461}
  task_18: {agent: agent_8, tick: 492}
  task_19: {agent: agent_7, tick: 435}
  task_20: {agent: agent_9, tick: 242}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_2, tick: 259}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_3, tick: 420}
  task_25: {agent: agent_7, tick: 514}
  task_26: {agent: agent_2, tick: 513}
  task_27: {agent: agent_5, tick: 403}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_5, tick: 486}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_8, tick: 47}
  task_32: {agent: agent_0, tick: 72}
  task_33: {agent: agent_5, tick: 534}
  task_34: {agent: agent_3, tick: 531}
  task_35: {agent: agent_3, tick: 381}
  task_36: {agent: agent_0, tick: 451}
  task_37: {agent: agent_4, tick: 217}
  task_38: {agent: agent_6, tick: 221}
  task_39: {agent: agent_6, tick: 284}
  task_40: {agent: agent_9, tick: 65}
  task_41: {agent: agent_5, tick: 271}
  task_42: {agent: agent_9, tick: 293}
  task_43: {agent: agent_7, tick: 281}
  task_44: {agent: agent_8, tick: 168}
  task_45: {agent: agent_3, tick: 270}
  task_46: {agent: agent_6, tick: 84}
  task_47: {agent: agent_0, tick: 261}
  task_48: {agent: agent_4, tick: 500}
  task_49: {agent: agent_8, tick: 392}
wall_time_s: 0.240084063
