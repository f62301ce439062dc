mission: problem_1
approach: planner
seed: 112006
makespan_ticks: 509
tick_s: 1.0
failures:
  - {agent: agent_7, tick: 121, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_3, tick: 303, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 299}
  task_1: {agent: agent_0, tick: 376}
  task_2: {agent: agent_9, tick: 207}
  task_3: {agent: agent_4, tick: 121}
  task_4: {agent: agent_6, tick: 35}
  task_5: {agent: agent_0, tick: 107}
  task_6: {agent: agent_5, tick: 70}
  task_7: {agent: agent_6, tick: 117}
  task_8: {agent: agent_2, tick: 108}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_6, tick: 508}
  task_11: {agent: agent_5, tick: 206}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_6, tick: 450}
  task_14: {agent: agent_6, tick: 481}
  task_15: {agent: agent_8, tick: 262}
  task_16: {agent: agent_3, tick: 89}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_8, tick: 82}
  task_19: {agent: agent_8, tick: 504}
  task_20: {agent: agent_9, tick: 429}
  task_21: {agent: agent_5, tick: 448}
  task_22: {agent: agent_3, tick: 284}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_6, tick: 243}
  task_25: {agent: agent_3, tick: 213}
  task_26: {agent: agent_4, tick: 436}
  task_27: {agent: agent_2, tick: 455}
  task_28: {agent: agent_1, tick: 486}
  task_29: {agent: agent_1, tick: 111}
  task_30: {agent: agent_0, tick: 483}
  task_31: {agent: agent_3, tick: 46}
  task_32: {agent: agent_0, tick: 454}
  task_33: {agent: agent_5, tick: 494}
  task_34: {agent: agent_2, tick: 400}
  task_35: {agent: agent_6, tick: 205}
  task_36: {agent: agent_1, tick: 269}
  task_37: {agent: agent_1, tick: 421}
  task_38: {agent: agent_4, tick: 255}
  task_39: {agent: agent_9, tick: 290}
  task_40: {agent: agent_2, tick: 247}
  task_41: {agent: agent_2, tick: 499}
  task_42: {agent: agent_0, tick: 222}
  task_43: {agent: agent_8, tick: 414}
  task_44: {agent: agent_5, tick: 282}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_5, tick: 397}
  task_47: {agent: agent_0, tick: 64}
  task_48: {agent: agent_0, tick: 285}
  task_49: {agent: agent_5, tick: 239}
wall_time_s: 0.306310023
