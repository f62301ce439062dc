mission: problem_1
approach: planner
seed: 112005
makespan_ticks: 589
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 68, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 357, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 343}
  task_1: {agent: agent_2, tick: 185}
  task_2: {agent: agent_6, tick: 561}
  task_3: {agent: agent_6, tick: 299}
  task_4: {agent: agent_6, tick: 336}
  task_5: {agent: agent_1, tick: 486}
  task_6: {agent: agent_2, tick: 247}
  task_7: {agent: agent_1, tick: 259}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 279}
  task_10: {agent: agent_5, tick: 587}
  task_11: {agent: agent_5, tick: 308}
  task_12: {agent: agent_2, tick: 327}
  task_13: {agent: agent_5, tick: 516}
  task_14: {agent: agent_7, tick: 194}
  task_15: {agent: agent_6, tick: 541}
  task_16: {agent: agent_5, tick: 358}
  task_17: {agent: agent_9, tick: 538}
  task_18: {agent: agent_5, tick: 228}
  task_19: {agent: agent_7, tick: 585}
  task_20: {agent: agent_9, tick: 224}
  task_21: {agent: agent_2, tick: 588}
  task_22: {agent: agent_3, tick: 583}
  task_23: {agent: agent_3, tick: 330}
  task_24: {agent: agent_7, tick: 514}
  task_25: {agent: agent_5, tick: 555}
  task_26: {agent: agent_1, tick: 565}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_5, tick: 249}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_3, tick: 302}
  task_32: {agent: agent_2, tick: 518}
  task_33: {agent: agent_6, tick: 218}
  task_34: {agent: agent_3, tick: 254}
  task_35: {agent: agent_2, tick: 276}
  task_36: {agent: agent_4, tick: 238}
  task_37: {agent: agent_4, tick: 289}
  task_38: {agent: agent_4, tick: 584}
  task_39: {agent: agent_9, tick: 279}
  task_40: {agent: agent_9, tick: 357}
  task_41: {agent: agent_3, tick: 212}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_8, tick: 219}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_7, tick: 298}
  task_46: {agent: agent_6, tick: 38}
  task_47: {agent: agent_6, tick: 64}
  task_48: {agent: agent_4, tick: 520}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.244223973
