mission: problem_1
approach: planner
seed: 111012
makespan_ticks: 494
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 111, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 371}
  task_1: {agent: agent_4, tick: 400}
  task_2: {agent: agent_9, tick: 32}
  task_3: {agent: agent_4, tick: 484}
  task_4: {agent: agent_0, tick: 26}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_2, tick: 94}
  task_7: {agent: agent_1, tick: 475}
  task_8: {agent: agent_5, tick: 328}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_3, tick: 437}
  task_11: {agent: agent_6, tick: 337}
  task_12: {agent: agent_3, tick: 109}
  task_13: {agent: agent_3, tick: 353}
  task_14: {agent: agent_7, tick: 483}
  task_15: {agent: agent_8, tick: 406}
  task_16: {agent: agent_3, tick: 293}
  task_17: {agent: agent_9, tick: 482}
  task_18: {agent: agent_7, tick: 83}
  task_19: {agent: agent_7, tick: 363}
  task_20: {agent: agent_9, tick: 322}
  task_21: {agent: agent_6, tick: 491}
  task_22: {agent: agent_3, tick: 415}
  task_23: {agent: agent_0, tick: 82}
  task_24: {agent: agent_7, tick: 420}
  task_25: {agent: agent_3, tick: 470}
  task_26: {agent: agent_5, tick: 272}
  task_27: {agent: agent_6, tick: 256}
  task_28: {agent: agent_1, tick: 384}
  task_29: {agent: agent_0, tick: 281}
  task_30: {agent: agent_0, tick: 380}
  task_31: {agent: agent_8, tick: 493}
  task_32: {agent: agent_0, tick: 351}
  task_33: {agent: agent_6, tick: 433}
  task_34: {agent: agent_6, tick: 293}
  task_35: {agent: agent_5, tick: 372}
  task_36: {agent: agent_4, tick: 264}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 286}
  task_39: {agent: agent_9, tick: 240}
  task_40: {agent: agent_2, tick: 46}
  task_41: {agent: agent_6, tick: 110}
  task_42: {agent: agent_9, tick: 372}
  task_43: {agent: agent_5, tick: 443}
  task_44: {agent: agent_5, tick: 492}
  task_45: {agent: agent_7, tick: 284}
  task_46: {agent: agent_8, tick: 299}
  task_47: {agent: agent_0, tick: 445}
  task_48: {agent: agent_5, tick: 107}
  task_49: {agent: agent_8, tick: 448}
wall_time_s: 0.553762121
