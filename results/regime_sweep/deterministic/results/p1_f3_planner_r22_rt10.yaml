mission: problem_1
approach: planner
seed: 113022
makespan_ticks: 513
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 134, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 231, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 370, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 192}
  task_1: {agent: agent_1, tick: 318}
  task_2: {agent: agent_9, tick: 336}
  task_3: {agent: agent_2, tick: 493}
  task_4: {agent: agent_4, tick: 180}
  task_5: {agent: agent_3, tick: 501}
  task_6: {agent: agent_3, tick: 166}
  task_7: {agent: agent_4, tick: 308}
  task_8: {agent: agent_6, tick: 64}
  task_9: {agent: agent_8, tick: 128}
  task_10: {agent: agent_5, tick: 401}
  task_11: {agent: agent_3, tick: 229}
  task_12: {agent: agent_6, tick: 113}
  task_13: {agent: agent_3, tick: 100}
  task_14: {agent: agent_7, tick: 319}
  task_15: {agent: agent_3, tick: 334}
  task_16: {agent: agent_7, tick: 358}
  task_17: {agent: agent_6, tick: 414}
  task_18: {agent: agent_8, tick: 88}
  task_19: {agent: agent_7, tick: 110}
  task_20: {agent: agent_9, tick: 436}
  task_21: {agent: agent_2, tick: 86}
  task_22: {agent: agent_5, tick: 461}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_6, tick: 182}
  task_25: {agent: agent_7, tick: 413}
  task_26: {agent: agent_1, tick: 126}
  task_27: {agent: agent_2, tick: 280}
  task_28: {agent: agent_5, tick: 209}
  task_29: {agent: agent_2, tick: 412}
  task_30: {agent: agent_9, tick: 85}
  task_31: {agent: agent_6, tick: 310}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_3, tick: 444}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 201}
  task_36: {agent: agent_4, tick: 512}
  task_37: {agent: agent_4, tick: 472}
  task_38: {agent: agent_1, tick: 288}
  task_39: {agent: agent_9, tick: 198}
  task_40: {agent: agent_9, tick: 284}
  task_41: {agent: agent_6, tick: 355}
  task_42: {agent: agent_0, tick: 112}
  task_43: {agent: agent_7, tick: 214}
  task_44: {agent: agent_5, tick: 269}
  task_45: {agent: agent_5, tick: 58}
  task_46: {agent: agent_6, tick: 511}
  task_47: {agent: agent_2, tick: 116}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.310565524
