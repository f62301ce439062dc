mission: problem_1
approach: planner
seed: 112024
makespan_ticks: 503
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 83, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_5, tick: 268, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 200}
  task_1: {agent: agent_2, tick: 359}
  task_2: {agent: agent_0, tick: 180}
  task_3: {agent: agent_5, tick: 260}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_5, tick: 177}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_0, tick: 78}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 429}
  task_10: {agent: agent_3, tick: 78}
  task_11: {agent: agent_8, tick: 183}
  task_12: {agent: agent_2, tick: 266}
  task_13: {agent: agent_3, tick: 189}
  task_14: {agent: agent_6, tick: 236}
  task_15: {agent: agent_8, tick: 387}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_0, tick: 439}
  task_18: {agent: agent_8, tick: 476}
  task_19: {agent: agent_7, tick: 502}
  task_20: {agent: agent_9, tick: 384}
  task_21: {agent: agent_3, tick: 418}
  task_22: {agent: agent_6, tick: 206}
  task_23: {agent: agent_0, tick: 400}
  task_24: {agent: agent_7, tick: 196}
  task_25: {agent: agent_6, tick: 265}
  task_26: {agent: agent_1, tick: 476}
  task_27: {agent: agent_2, tick: 482}
  task_28: {agent: agent_0, tick: 500}
  task_29: {agent: agent_1, tick: 379}
  task_30: {agent: agent_2, tick: 389}
  task_31: {agent: agent_6, tick: 441}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_3, tick: 464}
  task_34: {agent: agent_6, tick: 393}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_2, tick: 178}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 257}
  task_39: {agent: agent_9, tick: 206}
  task_40: {agent: agent_2, tick: 75}
  task_41: {agent: agent_6, tick: 485}
  task_42: {agent: agent_9, tick: 435}
  task_43: {agent: agent_7, tick: 412}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 258}
  task_46: {agent: agent_3, tick: 499}
  task_47: {agent: agent_9, tick: 483}
  task_48: {agent: agent_0, tick: 257}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.257941767
