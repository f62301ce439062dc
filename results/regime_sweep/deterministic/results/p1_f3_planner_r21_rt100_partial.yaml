mission: problem_1
approach: planner
seed: 113021
makespan_ticks: 676
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 233, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_6, tick: 369, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_6, tick: 521, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 370}
  task_1: {agent: agent_4, tick: 118}
  task_2: {agent: agent_0, tick: 33}
  task_3: {agent: agent_1, tick: 143}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_5, tick: 208}
  task_7: {agent: agent_4, tick: 207}
  task_8: {agent: agent_5, tick: 151}
  task_9: {agent: agent_7, tick: 201}
  task_10: {agent: agent_5, tick: 484}
  task_11: {agent: agent_7, tick: 342}
  task_12: {agent: agent_5, tick: 675}
  task_13: {agent: agent_3, tick: 169}
  task_14: {agent: agent_5, tick: 359}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_0, tick: 370}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_8, tick: 205}
  task_20: {agent: agent_9, tick: 138}
  task_21: {agent: agent_6, tick: 209}
  task_22: {agent: agent_2, tick: 119}
  task_23: {agent: agent_4, tick: 494}
  task_24: {agent: agent_3, tick: 369}
  task_25: {agent: agent_8, tick: 482}
  task_26: {agent: agent_0, tick: 105}
  task_27: {agent: agent_2, tick: 508}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_4, tick: 661}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_7, tick: 643}
  task_32: {agent: agent_0, tick: 176}
  task_33: {agent: agent_3, tick: 668}
  task_34: {agent: agent_2, tick: 193}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_3, tick: 66}
  task_37: {agent: agent_3, tick: 117}
  task_38: {agent: agent_5, tick: 88}
  task_39: {agent: agent_9, tick: 193}
  task_40: {agent: agent_9, tick: 369}
  task_41: {agent: agent_2, tick: 656}
  task_42: {agent: agent_9, tick: 66}
  task_43: {agent: agent_7, tick: 141}
  task_44: {agent: agent_6, tick: 98}
  task_45: {agent: agent_8, tick: 126}
  task_46: {agent: agent_6, tick: 234}
  task_47: {agent: agent_6, tick: 160}
  task_48: {agent: agent_1, tick: 218}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.316666579
