mission: problem_1
approach: planner
seed: 112005
makespan_ticks: 409
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 68, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 267, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 253}
  task_1: {agent: agent_2, tick: 95}
  task_2: {agent: agent_6, tick: 381}
  task_3: {agent: agent_6, tick: 209}
  task_4: {agent: agent_6, tick: 246}
  task_5: {agent: agent_1, tick: 306}
  task_6: {agent: agent_2, tick: 157}
  task_7: {agent: agent_1, tick: 169}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 189}
  task_10: {agent: agent_5, tick: 407}
  task_11: {agent: agent_5, tick: 218}
  task_12: {agent: agent_2, tick: 237}
  task_13: {agent: agent_5, tick: 336}
  task_14: {agent: agent_7, tick: 104}
  task_15: {agent: agent_6, tick: 361}
  task_16: {agent: agent_5, tick: 268}
  task_17: {agent: agent_9, tick: 358}
  task_18: {agent: agent_5, tick: 138}
  task_19: {agent: agent_7, tick: 405}
  task_20: {agent: agent_9, tick: 134}
  task_21: {agent: agent_2, tick: 408}
  task_22: {agent: agent_3, tick: 403}
  task_23: {agent: agent_3, tick: 240}
  task_24: {agent: agent_7, tick: 334}
  task_25: {agent: agent_5, tick: 375}
  task_26: {agent: agent_1, tick: 385}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_5, tick: 159}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_3, tick: 212}
  task_32: {agent: agent_2, tick: 338}
  task_33: {agent: agent_6, tick: 128}
  task_34: {agent: agent_3, tick: 164}
  task_35: {agent: agent_2, tick: 186}
  task_36: {agent: agent_4, tick: 148}
  task_37: {agent: agent_4, tick: 199}
  task_38: {agent: agent_4, tick: 404}
  task_39: {agent: agent_9, tick: 189}
  task_40: {agent: agent_9, tick: 267}
  task_41: {agent: agent_3, tick: 122}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_8, tick: 129}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_7, tick: 208}
  task_46: {agent: agent_6, tick: 38}
  task_47: {agent: agent_6, tick: 64}
  task_48: {agent: agent_4, tick: 340}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.461253807
