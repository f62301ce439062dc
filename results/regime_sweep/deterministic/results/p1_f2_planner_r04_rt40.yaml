mission: problem_1
approach: planner
seed: 112004
makespan_ticks: 484
tick_s: 1.0
failures:
  - {agent: agent_1, tick: 78, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 212, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 167}
  task_1: {agent: agent_6, tick: 68}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_0, tick: 476}
  task_4: {agent: agent_0, tick: 36}
  task_5: {agent: agent_4, tick: 195}
  task_6: {agent: agent_2, tick: 380}
  task_7: {agent: agent_0, tick: 306}
  task_8: {agent: agent_6, tick: 161}
  task_9: {agent: agent_5, tick: 177}
  task_10: {agent: agent_3, tick: 371}
  task_11: {agent: agent_5, tick: 421}
  task_12: {agent: agent_3, tick: 483}
  task_13: {agent: agent_0, tick: 195}
  task_14: {agent: agent_7, tick: 162}
  task_15: {agent: agent_8, tick: 476}
  task_16: {agent: agent_7, tick: 71}
  task_17: {agent: agent_9, tick: 301}
  task_18: {agent: agent_7, tick: 361}
  task_19: {agent: agent_8, tick: 360}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_2, tick: 294}
  task_22: {agent: agent_3, tick: 349}
  task_23: {agent: agent_5, tick: 481}
  task_24: {agent: agent_8, tick: 288}
  task_25: {agent: agent_7, tick: 191}
  task_26: {agent: agent_4, tick: 372}
  task_27: {agent: agent_3, tick: 202}
  task_28: {agent: agent_4, tick: 449}
  task_29: {agent: agent_5, tick: 362}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_5, tick: 453}
  task_32: {agent: agent_0, tick: 399}
  task_33: {agent: agent_5, tick: 329}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_3, tick: 432}
  task_36: {agent: agent_2, tick: 474}
  task_37: {agent: agent_2, tick: 434}
  task_38: {agent: agent_4, tick: 165}
  task_39: {agent: agent_9, tick: 432}
  task_40: {agent: agent_0, tick: 148}
  task_41: {agent: agent_3, tick: 153}
  task_42: {agent: agent_9, tick: 152}
  task_43: {agent: agent_8, tick: 187}
  task_44: {agent: agent_8, tick: 67}
  task_45: {agent: agent_7, tick: 483}
  task_46: {agent: agent_7, tick: 405}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 310}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.269159218
