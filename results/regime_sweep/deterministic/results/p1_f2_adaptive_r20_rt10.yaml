mission: problem_1
approach: adaptive
seed: 112020
makespan_ticks: 436
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 85, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_3, tick: 237, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 1, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 358}
  task_1: {agent: agent_1, tick: 138}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_1, tick: 352}
  task_4: {agent: agent_2, tick: 189}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_4, tick: 297}
  task_8: {agent: agent_6, tick: 173}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_5, tick: 194}
  task_11: {agent: agent_7, tick: 200}
  task_12: {agent: agent_6, tick: 221}
  task_13: {agent: agent_4, tick: 350}
  task_14: {agent: agent_8, tick: 321}
  task_15: {agent: agent_7, tick: 315}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_2, tick: 357}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_6, tick: 291}
  task_20: {agent: agent_0, tick: 312}
  task_21: {agent: agent_2, tick: 142}
  task_22: {agent: agent_5, tick: 254}
  task_23: {agent: agent_2, tick: 373}
  task_24: {agent: agent_8, tick: 259}
  task_25: {agent: agent_8, tick: 351}
  task_26: {agent: agent_4, tick: 150}
  task_27: {agent: agent_5, tick: 352}
  task_28: {agent: agent_2, tick: 435}
  task_29: {agent: agent_0, tick: 130}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_5, tick: 385}
  task_32: {agent: agent_0, tick: 84}
  task_33: {agent: agent_3, tick: 186}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 230}
  task_38: {agent: agent_1, tick: 201}
  task_39: {agent: agent_6, tick: 344}
  task_40: {agent: agent_2, tick: 231}
  task_41: {agent: agent_2, tick: 306}
  task_42: {agent: agent_0, tick: 240}
  task_43: {agent: agent_7, tick: 146}
  task_44: {agent: agent_7, tick: 348}
  task_45: {agent: agent_8, tick: 191}
  task_46: {agent: agent_8, tick: 113}
  task_47: {agent: agent_0, tick: 180}
  task_48: {agent: agent_1, tick: 274}
  task_49: {agent: agent_7, tick: 233}
wall_time_s: 0.278172845
