mission: problem_1
approach: planner
seed: 111018
makespan_ticks: 405
tick_s: 1.0
failures:
  - {agent: agent_1, tick: 155, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 85}
  task_1: {agent: agent_6, tick: 389}
  task_2: {agent: agent_9, tick: 397}
  task_3: {agent: agent_4, tick: 274}
  task_4: {agent: agent_0, tick: 221}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_3, tick: 353}
  task_7: {agent: agent_3, tick: 404}
  task_8: {agent: agent_2, tick: 375}
  task_9: {agent: agent_6, tick: 55}
  task_10: {agent: agent_5, tick: 284}
  task_11: {agent: agent_6, tick: 117}
  task_12: {agent: agent_6, tick: 291}
  task_13: {agent: agent_1, tick: 105}
  task_14: {agent: agent_8, tick: 143}
  task_15: {agent: agent_8, tick: 319}
  task_16: {agent: agent_8, tick: 60}
  task_17: {agent: agent_0, tick: 114}
  task_18: {agent: agent_7, tick: 49}
  task_19: {agent: agent_7, tick: 273}
  task_20: {agent: agent_9, tick: 357}
  task_21: {agent: agent_2, tick: 294}
  task_22: {agent: agent_5, tick: 344}
  task_23: {agent: agent_0, tick: 76}
  task_24: {agent: agent_7, tick: 330}
  task_25: {agent: agent_8, tick: 107}
  task_26: {agent: agent_0, tick: 312}
  task_27: {agent: agent_3, tick: 81}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_4, tick: 404}
  task_30: {agent: agent_0, tick: 243}
  task_31: {agent: agent_3, tick: 237}
  task_32: {agent: agent_9, tick: 262}
  task_33: {agent: agent_2, tick: 129}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 398}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_3, tick: 313}
  task_38: {agent: agent_0, tick: 381}
  task_39: {agent: agent_6, tick: 342}
  task_40: {agent: agent_9, tick: 65}
  task_41: {agent: agent_3, tick: 126}
  task_42: {agent: agent_2, tick: 61}
  task_43: {agent: agent_8, tick: 389}
  task_44: {agent: agent_7, tick: 397}
  task_45: {agent: agent_5, tick: 129}
  task_46: {agent: agent_7, tick: 92}
  task_47: {agent: agent_2, tick: 244}
  task_48: {agent: agent_4, tick: 350}
  task_49: {agent: agent_6, tick: 94}
wall_time_s: 0.241685534
