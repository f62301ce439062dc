mission: problem_1
approach: planner
seed: 111002
makespan_ticks: 442
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 85, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 62}
  task_1: {agent: agent_5, tick: 217}
  task_2: {agent: agent_9, tick: 343}
  task_3: {agent: agent_1, tick: 436}
  task_4: {agent: agent_4, tick: 291}
  task_5: {agent: agent_6, tick: 357}
  task_6: {agent: agent_2, tick: 303}
  task_7: {agent: agent_1, tick: 250}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 62}
  task_10: {agent: agent_3, tick: 256}
  task_11: {agent: agent_8, tick: 351}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_1, tick: 303}
  task_14: {agent: agent_3, tick: 72}
  task_15: {agent: agent_7, tick: 410}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_9, tick: 429}
  task_18: {agent: agent_8, tick: 428}
  task_19: {agent: agent_7, tick: 256}
  task_20: {agent: agent_9, tick: 292}
  task_21: {agent: agent_6, tick: 292}
  task_22: {agent: agent_3, tick: 234}
  task_23: {agent: agent_3, tick: 426}
  task_24: {agent: agent_7, tick: 314}
  task_25: {agent: agent_8, tick: 270}
  task_26: {agent: agent_4, tick: 372}
  task_27: {agent: agent_2, tick: 441}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_6, tick: 225}
  task_30: {agent: agent_9, tick: 327}
  task_31: {agent: agent_3, tick: 398}
  task_32: {agent: agent_6, tick: 69}
  task_33: {agent: agent_5, tick: 412}
  task_34: {agent: agent_2, tick: 386}
  task_35: {agent: agent_2, tick: 268}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 260}
  task_38: {agent: agent_6, tick: 413}
  task_39: {agent: agent_2, tick: 214}
  task_40: {agent: agent_2, tick: 334}
  task_41: {agent: agent_3, tick: 367}
  task_42: {agent: agent_9, tick: 219}
  task_43: {agent: agent_5, tick: 296}
  task_44: {agent: agent_5, tick: 345}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_6, tick: 316}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 435}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.171142202
