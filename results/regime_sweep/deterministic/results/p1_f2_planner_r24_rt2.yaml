mission: problem_1
approach: planner
seed: 112024
makespan_ticks: 387
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 83, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_5, tick: 210, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 142}
  task_1: {agent: agent_2, tick: 243}
  task_2: {agent: agent_0, tick: 122}
  task_3: {agent: agent_5, tick: 202}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_5, tick: 119}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_0, tick: 78}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 257}
  task_10: {agent: agent_3, tick: 78}
  task_11: {agent: agent_8, tick: 125}
  task_12: {agent: agent_2, tick: 208}
  task_13: {agent: agent_3, tick: 131}
  task_14: {agent: agent_6, tick: 178}
  task_15: {agent: agent_8, tick: 216}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_0, tick: 323}
  task_18: {agent: agent_8, tick: 304}
  task_19: {agent: agent_7, tick: 386}
  task_20: {agent: agent_9, tick: 230}
  task_21: {agent: agent_3, tick: 302}
  task_22: {agent: agent_6, tick: 148}
  task_23: {agent: agent_0, tick: 284}
  task_24: {agent: agent_7, tick: 138}
  task_25: {agent: agent_6, tick: 207}
  task_26: {agent: agent_1, tick: 360}
  task_27: {agent: agent_2, tick: 366}
  task_28: {agent: agent_0, tick: 384}
  task_29: {agent: agent_1, tick: 263}
  task_30: {agent: agent_2, tick: 273}
  task_31: {agent: agent_6, tick: 325}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_3, tick: 348}
  task_34: {agent: agent_6, tick: 277}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_2, tick: 120}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 199}
  task_39: {agent: agent_9, tick: 148}
  task_40: {agent: agent_2, tick: 75}
  task_41: {agent: agent_6, tick: 369}
  task_42: {agent: agent_9, tick: 280}
  task_43: {agent: agent_7, tick: 296}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 200}
  task_46: {agent: agent_3, tick: 383}
  task_47: {agent: agent_9, tick: 328}
  task_48: {agent: agent_0, tick: 199}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.289565526
