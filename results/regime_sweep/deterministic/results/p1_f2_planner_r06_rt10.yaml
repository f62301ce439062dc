mission: problem_1
approach: planner
seed: 112006
makespan_ticks: 409
tick_s: 1.0
failures:
  - {agent: agent_7, tick: 121, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_3, tick: 253, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 249}
  task_1: {agent: agent_0, tick: 276}
  task_2: {agent: agent_9, tick: 157}
  task_3: {agent: agent_4, tick: 121}
  task_4: {agent: agent_6, tick: 35}
  task_5: {agent: agent_0, tick: 107}
  task_6: {agent: agent_5, tick: 70}
  task_7: {agent: agent_6, tick: 117}
  task_8: {agent: agent_2, tick: 108}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_6, tick: 408}
  task_11: {agent: agent_5, tick: 156}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_6, tick: 350}
  task_14: {agent: agent_6, tick: 381}
  task_15: {agent: agent_8, tick: 212}
  task_16: {agent: agent_3, tick: 89}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_8, tick: 82}
  task_19: {agent: agent_8, tick: 404}
  task_20: {agent: agent_9, tick: 329}
  task_21: {agent: agent_5, tick: 348}
  task_22: {agent: agent_3, tick: 234}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_6, tick: 193}
  task_25: {agent: agent_3, tick: 163}
  task_26: {agent: agent_4, tick: 336}
  task_27: {agent: agent_2, tick: 355}
  task_28: {agent: agent_1, tick: 386}
  task_29: {agent: agent_1, tick: 111}
  task_30: {agent: agent_0, tick: 383}
  task_31: {agent: agent_3, tick: 46}
  task_32: {agent: agent_0, tick: 354}
  task_33: {agent: agent_5, tick: 394}
  task_34: {agent: agent_2, tick: 300}
  task_35: {agent: agent_6, tick: 155}
  task_36: {agent: agent_1, tick: 219}
  task_37: {agent: agent_1, tick: 321}
  task_38: {agent: agent_4, tick: 205}
  task_39: {agent: agent_9, tick: 240}
  task_40: {agent: agent_2, tick: 197}
  task_41: {agent: agent_2, tick: 399}
  task_42: {agent: agent_0, tick: 172}
  task_43: {agent: agent_8, tick: 314}
  task_44: {agent: agent_5, tick: 232}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_5, tick: 297}
  task_47: {agent: agent_0, tick: 64}
  task_48: {agent: agent_0, tick: 235}
  task_49: {agent: agent_5, tick: 189}
wall_time_s: 0.871641391
