mission: problem_1
approach: planner
seed: 111008
makespan_ticks: 392
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 109, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 386}
  task_1: {agent: agent_0, tick: 168}
  task_2: {agent: agent_9, tick: 198}
  task_3: {agent: agent_0, tick: 326}
  task_4: {agent: agent_5, tick: 40}
  task_5: {agent: agent_4, tick: 286}
  task_6: {agent: agent_2, tick: 389}
  task_7: {agent: agent_1, tick: 218}
  task_8: {agent: agent_3, tick: 268}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_3, tick: 69}
  task_11: {agent: agent_8, tick: 294}
  task_12: {agent: agent_3, tick: 211}
  task_13: {agent: agent_2, tick: 319}
  task_14: {agent: agent_6, tick: 379}
  task_15: {agent: agent_5, tick: 270}
  task_16: {agent: agent_6, tick: 190}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_8, tick: 235}
  task_19: {agent: agent_7, tick: 110}
  task_20: {agent: agent_0, tick: 234}
  task_21: {agent: agent_3, tick: 348}
  task_22: {agent: agent_6, tick: 350}
  task_23: {agent: agent_1, tick: 336}
  task_24: {agent: agent_7, tick: 206}
  task_25: {agent: agent_8, tick: 380}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_2, tick: 188}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_3, tick: 388}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_6, tick: 104}
  task_32: {agent: agent_0, tick: 391}
  task_33: {agent: agent_5, tick: 348}
  task_34: {agent: agent_2, tick: 88}
  task_35: {agent: agent_6, tick: 263}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_1, tick: 273}
  task_38: {agent: agent_4, tick: 342}
  task_39: {agent: agent_9, tick: 390}
  task_40: {agent: agent_2, tick: 341}
  task_41: {agent: agent_2, tick: 233}
  task_42: {agent: agent_9, tick: 321}
  task_43: {agent: agent_5, tick: 108}
  task_44: {agent: agent_5, tick: 199}
  task_45: {agent: agent_7, tick: 385}
  task_46: {agent: agent_5, tick: 383}
  task_47: {agent: agent_9, tick: 261}
  task_48: {agent: agent_4, tick: 247}
  task_49: {agent: agent_7, tick: 282}
wall_time_s: 0.178851848
