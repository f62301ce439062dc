mission: problem_1
approach: glocal
seed: 112018
makespan_ticks: 384
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 239, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 326, repaired_by: agents, cause: injected, kind: partial, capability: camera}
replans: {planner: 0, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 159}
  task_1: {agent: agent_0, tick: 131}
  task_2: {agent: agent_0, tick: 33}
  task_3: {agent: agent_0, tick: 215}
  task_4: {agent: agent_5, tick: 40}
  task_5: {agent: agent_5, tick: 349}
  task_6: {agent: agent_2, tick: 358}
  task_7: {agent: agent_1, tick: 273}
  task_8: {agent: agent_5, tick: 302}
  task_9: {agent: agent_3, tick: 153}
  task_10: {agent: agent_2, tick: 246}
  task_11: {agent: agent_3, tick: 81}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_7, tick: 282}
  task_15: {agent: agent_5, tick: 207}
  task_16: {agent: agent_7, tick: 71}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_8, tick: 287}
  task_20: {agent: agent_9, tick: 266}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_2, tick: 306}
  task_23: {agent: agent_1, tick: 157}
  task_24: {agent: agent_8, tick: 216}
  task_25: {agent: agent_7, tick: 311}
  task_26: {agent: agent_4, tick: 237}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_5, tick: 131}
  task_29: {agent: agent_0, tick: 317}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_6, tick: 231}
  task_32: {agent: agent_0, tick: 279}
  task_33: {agent: agent_6, tick: 134}
  task_34: {agent: agent_6, tick: 318}
  task_35: {agent: agent_2, tick: 191}
  task_36: {agent: agent_2, tick: 136}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_4, tick: 306}
  task_39: {agent: agent_9, tick: 321}
  task_40: {agent: agent_2, tick: 107}
  task_41: {agent: agent_6, tick: 276}
  task_42: {agent: agent_9, tick: 194}
  task_43: {agent: agent_8, tick: 160}
  task_44: {agent: agent_5, tick: 75}
  task_45: {agent: agent_7, tick: 189}
  task_46: {agent: agent_3, tick: 383}
  task_47: {agent: agent_6, tick: 89}
  task_48: {agent: agent_0, tick: 111}
  task_49: {agent: agent_3, tick: 114}
wall_time_s: 0.181408254
