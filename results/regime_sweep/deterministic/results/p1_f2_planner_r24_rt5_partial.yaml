mission: problem_1
approach: planner
seed: 112024
makespan_ticks: 369
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 83, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_3, tick: 191, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 288}
  task_1: {agent: agent_1, tick: 171}
  task_2: {agent: agent_0, tick: 282}
  task_3: {agent: agent_4, tick: 319}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_4, tick: 364}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_0, tick: 78}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_7, tick: 304}
  task_10: {agent: agent_3, tick: 78}
  task_11: {agent: agent_5, tick: 250}
  task_12: {agent: agent_2, tick: 368}
  task_13: {agent: agent_4, tick: 136}
  task_14: {agent: agent_3, tick: 337}
  task_15: {agent: agent_7, tick: 262}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_2, tick: 165}
  task_18: {agent: agent_8, tick: 345}
  task_19: {agent: agent_7, tick: 143}
  task_20: {agent: agent_0, tick: 177}
  task_21: {agent: agent_2, tick: 283}
  task_22: {agent: agent_3, tick: 141}
  task_23: {agent: agent_5, tick: 227}
  task_24: {agent: agent_3, tick: 274}
  task_25: {agent: agent_3, tick: 176}
  task_26: {agent: agent_1, tick: 366}
  task_27: {agent: agent_5, tick: 352}
  task_28: {agent: agent_0, tick: 344}
  task_29: {agent: agent_4, tick: 238}
  task_30: {agent: agent_9, tick: 230}
  task_31: {agent: agent_5, tick: 180}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 318}
  task_34: {agent: agent_6, tick: 188}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_6, tick: 138}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 243}
  task_39: {agent: agent_9, tick: 151}
  task_40: {agent: agent_2, tick: 75}
  task_41: {agent: agent_5, tick: 303}
  task_42: {agent: agent_0, tick: 246}
  task_43: {agent: agent_8, tick: 157}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 258}
  task_46: {agent: agent_7, tick: 364}
  task_47: {agent: agent_6, tick: 356}
  task_48: {agent: agent_1, tick: 151}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.633691543
