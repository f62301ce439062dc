mission: problem_1
approach: planner
seed: 112024
makespan_ticks: 559
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 83, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_3, tick: 286, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 478}
  task_1: {agent: agent_1, tick: 266}
  task_2: {agent: agent_0, tick: 472}
  task_3: {agent: agent_4, tick: 509}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_4, tick: 554}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_0, tick: 78}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_7, tick: 494}
  task_10: {agent: agent_3, tick: 78}
  task_11: {agent: agent_5, tick: 440}
  task_12: {agent: agent_2, tick: 558}
  task_13: {agent: agent_4, tick: 231}
  task_14: {agent: agent_3, tick: 527}
  task_15: {agent: agent_7, tick: 452}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_2, tick: 260}
  task_18: {agent: agent_8, tick: 535}
  task_19: {agent: agent_7, tick: 238}
  task_20: {agent: agent_0, tick: 272}
  task_21: {agent: agent_2, tick: 473}
  task_22: {agent: agent_3, tick: 236}
  task_23: {agent: agent_5, tick: 417}
  task_24: {agent: agent_3, tick: 464}
  task_25: {agent: agent_3, tick: 271}
  task_26: {agent: agent_1, tick: 556}
  task_27: {agent: agent_5, tick: 542}
  task_28: {agent: agent_0, tick: 534}
  task_29: {agent: agent_4, tick: 428}
  task_30: {agent: agent_9, tick: 420}
  task_31: {agent: agent_5, tick: 275}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 508}
  task_34: {agent: agent_6, tick: 283}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_6, tick: 233}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 433}
  task_39: {agent: agent_9, tick: 246}
  task_40: {agent: agent_2, tick: 75}
  task_41: {agent: agent_5, tick: 493}
  task_42: {agent: agent_0, tick: 436}
  task_43: {agent: agent_8, tick: 252}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 448}
  task_46: {agent: agent_7, tick: 554}
  task_47: {agent: agent_6, tick: 546}
  task_48: {agent: agent_1, tick: 246}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.325688829
