mission: problem_1
approach: planner
seed: 111028
makespan_ticks: 349
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 71, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 53}
  task_1: {agent: agent_6, tick: 179}
  task_2: {agent: agent_2, tick: 199}
  task_3: {agent: agent_4, tick: 162}
  task_4: {agent: agent_2, tick: 214}
  task_5: {agent: agent_4, tick: 331}
  task_6: {agent: agent_5, tick: 261}
  task_7: {agent: agent_6, tick: 269}
  task_8: {agent: agent_5, tick: 183}
  task_9: {agent: agent_7, tick: 122}
  task_10: {agent: agent_5, tick: 341}
  task_11: {agent: agent_8, tick: 289}
  task_12: {agent: agent_2, tick: 289}
  task_13: {agent: agent_1, tick: 345}
  task_14: {agent: agent_5, tick: 314}
  task_15: {agent: agent_8, tick: 210}
  task_16: {agent: agent_8, tick: 339}
  task_17: {agent: agent_9, tick: 166}
  task_18: {agent: agent_7, tick: 169}
  task_19: {agent: agent_7, tick: 340}
  task_20: {agent: agent_9, tick: 338}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_6, tick: 348}
  task_23: {agent: agent_1, tick: 124}
  task_24: {agent: agent_7, tick: 268}
  task_25: {agent: agent_3, tick: 238}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 336}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_1, tick: 192}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_8, tick: 271}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_2, tick: 111}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 227}
  task_36: {agent: agent_3, tick: 190}
  task_37: {agent: agent_1, tick: 293}
  task_38: {agent: agent_4, tick: 301}
  task_39: {agent: agent_2, tick: 340}
  task_40: {agent: agent_9, tick: 221}
  task_41: {agent: agent_3, tick: 125}
  task_42: {agent: agent_6, tick: 156}
  task_43: {agent: agent_8, tick: 132}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 124}
  task_46: {agent: agent_6, tick: 97}
  task_47: {agent: agent_2, tick: 149}
  task_48: {agent: agent_4, tick: 237}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.207064387
