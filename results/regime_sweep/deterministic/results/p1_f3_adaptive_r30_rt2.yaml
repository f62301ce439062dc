mission: problem_1
approach: adaptive
seed: 113030
makespan_ticks: 467
tick_s: 1.0
failures:
  - {agent: agent_1, tick: 138, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 284, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_7, tick: 359, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 290}
  task_1: {agent: agent_5, tick: 105}
  task_2: {agent: agent_0, tick: 102}
  task_3: {agent: agent_0, tick: 242}
  task_4: {agent: agent_4, tick: 38}
  task_5: {agent: agent_4, tick: 161}
  task_6: {agent: agent_2, tick: 324}
  task_7: {agent: agent_2, tick: 301}
  task_8: {agent: agent_2, tick: 108}
  task_9: {agent: agent_7, tick: 243}
  task_10: {agent: agent_5, tick: 330}
  task_11: {agent: agent_8, tick: 132}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_6, tick: 271}
  task_14: {agent: agent_5, tick: 250}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_8, tick: 81}
  task_17: {agent: agent_0, tick: 341}
  task_18: {agent: agent_8, tick: 466}
  task_19: {agent: agent_8, tick: 345}
  task_20: {agent: agent_2, tick: 212}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_5, tick: 309}
  task_23: {agent: agent_0, tick: 357}
  task_24: {agent: agent_6, tick: 189}
  task_25: {agent: agent_8, tick: 229}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 103}
  task_28: {agent: agent_3, tick: 289}
  task_29: {agent: agent_3, tick: 212}
  task_30: {agent: agent_0, tick: 86}
  task_31: {agent: agent_3, tick: 136}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 61}
  task_34: {agent: agent_3, tick: 352}
  task_35: {agent: agent_6, tick: 208}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_1, tick: 107}
  task_38: {agent: agent_4, tick: 132}
  task_39: {agent: agent_9, tick: 251}
  task_40: {agent: agent_9, tick: 329}
  task_41: {agent: agent_3, tick: 55}
  task_42: {agent: agent_9, tick: 183}
  task_43: {agent: agent_7, tick: 183}
  task_44: {agent: agent_7, tick: 104}
  task_45: {agent: agent_5, tick: 157}
  task_46: {agent: agent_7, tick: 329}
  task_47: {agent: agent_9, tick: 112}
  task_48: {agent: agent_4, tick: 235}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.344485644
