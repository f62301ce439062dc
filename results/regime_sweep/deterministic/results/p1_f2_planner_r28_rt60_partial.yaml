mission: problem_1
approach: planner
seed: 112028
makespan_ticks: 508
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 101, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_6, tick: 360, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 455}
  task_1: {agent: agent_1, tick: 324}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_4, tick: 303}
  task_4: {agent: agent_4, tick: 340}
  task_5: {agent: agent_4, tick: 100}
  task_6: {agent: agent_5, tick: 223}
  task_7: {agent: agent_1, tick: 211}
  task_8: {agent: agent_5, tick: 463}
  task_9: {agent: agent_7, tick: 59}
  task_10: {agent: agent_3, tick: 69}
  task_11: {agent: agent_3, tick: 269}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_0, tick: 351}
  task_14: {agent: agent_8, tick: 447}
  task_15: {agent: agent_6, tick: 493}
  task_16: {agent: agent_8, tick: 81}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_5, tick: 314}
  task_19: {agent: agent_8, tick: 268}
  task_20: {agent: agent_0, tick: 259}
  task_21: {agent: agent_6, tick: 260}
  task_22: {agent: agent_2, tick: 238}
  task_23: {agent: agent_0, tick: 495}
  task_24: {agent: agent_8, tick: 326}
  task_25: {agent: agent_3, tick: 102}
  task_26: {agent: agent_1, tick: 303}
  task_27: {agent: agent_2, tick: 459}
  task_28: {agent: agent_0, tick: 84}
  task_29: {agent: agent_4, tick: 451}
  task_30: {agent: agent_9, tick: 477}
  task_31: {agent: agent_3, tick: 250}
  task_32: {agent: agent_9, tick: 239}
  task_33: {agent: agent_6, tick: 306}
  task_34: {agent: agent_2, tick: 313}
  task_35: {agent: agent_5, tick: 507}
  task_36: {agent: agent_3, tick: 467}
  task_37: {agent: agent_3, tick: 344}
  task_38: {agent: agent_4, tick: 216}
  task_39: {agent: agent_9, tick: 331}
  task_40: {agent: agent_0, tick: 431}
  task_41: {agent: agent_2, tick: 504}
  task_42: {agent: agent_6, tick: 195}
  task_43: {agent: agent_7, tick: 321}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 231}
  task_46: {agent: agent_6, tick: 65}
  task_47: {agent: agent_6, tick: 45}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.248024111
