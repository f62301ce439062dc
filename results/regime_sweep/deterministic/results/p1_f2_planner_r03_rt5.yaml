mission: problem_1
approach: planner
seed: 112003
makespan_ticks: 444
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 87, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 183, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 144}
  task_1: {agent: agent_5, tick: 24}
  task_2: {agent: agent_2, tick: 38}
  task_3: {agent: agent_1, tick: 348}
  task_4: {agent: agent_0, tick: 340}
  task_5: {agent: agent_1, tick: 392}
  task_6: {agent: agent_2, tick: 222}
  task_7: {agent: agent_1, tick: 162}
  task_8: {agent: agent_5, tick: 75}
  task_9: {agent: agent_8, tick: 289}
  task_10: {agent: agent_3, tick: 371}
  task_11: {agent: agent_7, tick: 172}
  task_12: {agent: agent_2, tick: 303}
  task_13: {agent: agent_3, tick: 70}
  task_14: {agent: agent_8, tick: 414}
  task_15: {agent: agent_8, tick: 247}
  task_16: {agent: agent_8, tick: 363}
  task_17: {agent: agent_6, tick: 138}
  task_18: {agent: agent_5, tick: 367}
  task_19: {agent: agent_7, tick: 382}
  task_20: {agent: agent_9, tick: 173}
  task_21: {agent: agent_5, tick: 319}
  task_22: {agent: agent_3, tick: 431}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 311}
  task_25: {agent: agent_3, tick: 125}
  task_26: {agent: agent_5, tick: 172}
  task_27: {agent: agent_3, tick: 265}
  task_28: {agent: agent_1, tick: 245}
  task_29: {agent: agent_5, tick: 388}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_7, tick: 210}
  task_32: {agent: agent_0, tick: 317}
  task_33: {agent: agent_5, tick: 261}
  task_34: {agent: agent_3, tick: 209}
  task_35: {agent: agent_2, tick: 252}
  task_36: {agent: agent_3, tick: 322}
  task_37: {agent: agent_0, tick: 403}
  task_38: {agent: agent_0, tick: 150}
  task_39: {agent: agent_9, tick: 352}
  task_40: {agent: agent_0, tick: 421}
  task_41: {agent: agent_2, tick: 419}
  task_42: {agent: agent_0, tick: 241}
  task_43: {agent: agent_8, tick: 143}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 443}
  task_46: {agent: agent_7, tick: 83}
  task_47: {agent: agent_9, tick: 260}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.981257387
