mission: problem_1
approach: planner
seed: 112018
makespan_ticks: 440
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 239, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_3, tick: 289, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 159}
  task_1: {agent: agent_0, tick: 131}
  task_2: {agent: agent_0, tick: 33}
  task_3: {agent: agent_0, tick: 215}
  task_4: {agent: agent_5, tick: 40}
  task_5: {agent: agent_4, tick: 386}
  task_6: {agent: agent_5, tick: 409}
  task_7: {agent: agent_1, tick: 359}
  task_8: {agent: agent_5, tick: 352}
  task_9: {agent: agent_3, tick: 153}
  task_10: {agent: agent_6, tick: 433}
  task_11: {agent: agent_3, tick: 81}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_3, tick: 422}
  task_15: {agent: agent_5, tick: 207}
  task_16: {agent: agent_7, tick: 71}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_8, tick: 359}
  task_20: {agent: agent_9, tick: 365}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_6, tick: 411}
  task_23: {agent: agent_1, tick: 157}
  task_24: {agent: agent_8, tick: 216}
  task_25: {agent: agent_8, tick: 439}
  task_26: {agent: agent_4, tick: 237}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_5, tick: 131}
  task_29: {agent: agent_0, tick: 346}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_6, tick: 231}
  task_32: {agent: agent_0, tick: 416}
  task_33: {agent: agent_6, tick: 134}
  task_34: {agent: agent_2, tick: 383}
  task_35: {agent: agent_2, tick: 191}
  task_36: {agent: agent_2, tick: 136}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_4, tick: 356}
  task_39: {agent: agent_9, tick: 420}
  task_40: {agent: agent_2, tick: 107}
  task_41: {agent: agent_2, tick: 439}
  task_42: {agent: agent_9, tick: 194}
  task_43: {agent: agent_8, tick: 160}
  task_44: {agent: agent_5, tick: 75}
  task_45: {agent: agent_7, tick: 189}
  task_46: {agent: agent_7, tick: 424}
  task_47: {agent: agent_6, tick: 89}
  task_48: {agent: agent_0, tick: 111}
  task_49: {agent: agent_3, tick: 114}
wall_time_s: 0.49857623
