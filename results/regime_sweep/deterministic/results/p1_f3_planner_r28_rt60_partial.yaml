mission: problem_1
approach: planner
seed: 113028
makespan_ticks: 792
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 152, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_3, tick: 263, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 427, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 607}
  task_1: {agent: agent_0, tick: 336}
  task_2: {agent: agent_6, tick: 539}
  task_3: {agent: agent_0, tick: 87}
  task_4: {agent: agent_3, tick: 53}
  task_5: {agent: agent_2, tick: 359}
  task_6: {agent: agent_2, tick: 509}
  task_7: {agent: agent_1, tick: 150}
  task_8: {agent: agent_3, tick: 131}
  task_9: {agent: agent_6, tick: 117}
  task_10: {agent: agent_5, tick: 394}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_2, tick: 590}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_6, tick: 400}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_3, tick: 574}
  task_17: {agent: agent_9, tick: 407}
  task_18: {agent: agent_7, tick: 355}
  task_19: {agent: agent_5, tick: 100}
  task_20: {agent: agent_9, tick: 151}
  task_21: {agent: agent_2, tick: 254}
  task_22: {agent: agent_5, tick: 372}
  task_23: {agent: agent_3, tick: 716}
  task_24: {agent: agent_7, tick: 665}
  task_25: {agent: agent_3, tick: 622}
  task_26: {agent: agent_2, tick: 71}
  task_27: {agent: agent_2, tick: 704}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_3, tick: 389}
  task_30: {agent: agent_6, tick: 263}
  task_31: {agent: agent_8, tick: 57}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 61}
  task_34: {agent: agent_2, tick: 791}
  task_35: {agent: agent_2, tick: 539}
  task_36: {agent: agent_1, tick: 261}
  task_37: {agent: agent_1, tick: 586}
  task_38: {agent: agent_4, tick: 551}
  task_39: {agent: agent_9, tick: 633}
  task_40: {agent: agent_9, tick: 531}
  task_41: {agent: agent_2, tick: 748}
  task_42: {agent: agent_2, tick: 118}
  task_43: {agent: agent_7, tick: 141}
  task_44: {agent: agent_8, tick: 142}
  task_45: {agent: agent_7, tick: 598}
  task_46: {agent: agent_8, tick: 257}
  task_47: {agent: agent_0, tick: 126}
  task_48: {agent: agent_1, tick: 690}
  task_49: {agent: agent_8, tick: 99}
wall_time_s: 0.416712389
