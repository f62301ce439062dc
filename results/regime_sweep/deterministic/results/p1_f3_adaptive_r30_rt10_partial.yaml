mission: problem_1
approach: adaptive
seed: 113030
makespan_ticks: 383
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 138, repaired_by: agents, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_5, tick: 184, repaired_by: agents, cause: injected, kind: partial, capability: camera}
  - {agent: agent_6, tick: 221, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 3}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 214}
  task_1: {agent: agent_5, tick: 105}
  task_2: {agent: agent_0, tick: 102}
  task_3: {agent: agent_1, tick: 290}
  task_4: {agent: agent_4, tick: 38}
  task_5: {agent: agent_4, tick: 161}
  task_6: {agent: agent_6, tick: 159}
  task_7: {agent: agent_2, tick: 280}
  task_8: {agent: agent_2, tick: 108}
  task_9: {agent: agent_8, tick: 183}
  task_10: {agent: agent_3, tick: 382}
  task_11: {agent: agent_8, tick: 132}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_5, tick: 252}
  task_14: {agent: agent_6, tick: 211}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_8, tick: 81}
  task_17: {agent: agent_0, tick: 199}
  task_18: {agent: agent_8, tick: 230}
  task_19: {agent: agent_7, tick: 311}
  task_20: {agent: agent_9, tick: 285}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_5, tick: 313}
  task_23: {agent: agent_3, tick: 164}
  task_24: {agent: agent_7, tick: 239}
  task_25: {agent: agent_3, tick: 350}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 103}
  task_28: {agent: agent_3, tick: 227}
  task_29: {agent: agent_4, tick: 285}
  task_30: {agent: agent_0, tick: 86}
  task_31: {agent: agent_3, tick: 136}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 61}
  task_34: {agent: agent_3, tick: 289}
  task_35: {agent: agent_2, tick: 217}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_1, tick: 107}
  task_38: {agent: agent_4, tick: 132}
  task_39: {agent: agent_9, tick: 203}
  task_40: {agent: agent_0, tick: 254}
  task_41: {agent: agent_3, tick: 55}
  task_42: {agent: agent_2, tick: 159}
  task_43: {agent: agent_7, tick: 183}
  task_44: {agent: agent_7, tick: 104}
  task_45: {agent: agent_5, tick: 157}
  task_46: {agent: agent_8, tick: 273}
  task_47: {agent: agent_9, tick: 112}
  task_48: {agent: agent_1, tick: 212}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.095890157
