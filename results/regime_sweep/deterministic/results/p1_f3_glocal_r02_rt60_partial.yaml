mission: problem_1
approach: glocal
seed: 113002
makespan_ticks: 512
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 93, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_2, tick: 290, repaired_by: agents, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_0, tick: 370, repaired_by: agents, cause: injected, kind: partial, capability: gripper}
replans: {planner: 0, agents: 3}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 233}
  task_1: {agent: agent_0, tick: 27}
  task_2: {agent: agent_9, tick: 156}
  task_3: {agent: agent_1, tick: 218}
  task_4: {agent: agent_4, tick: 38}
  task_5: {agent: agent_0, tick: 129}
  task_6: {agent: agent_5, tick: 93}
  task_7: {agent: agent_1, tick: 104}
  task_8: {agent: agent_6, tick: 103}
  task_9: {agent: agent_8, tick: 158}
  task_10: {agent: agent_6, tick: 340}
  task_11: {agent: agent_3, tick: 40}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_6, tick: 306}
  task_14: {agent: agent_7, tick: 305}
  task_15: {agent: agent_5, tick: 235}
  task_16: {agent: agent_8, tick: 232}
  task_17: {agent: agent_6, tick: 511}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_7, tick: 232}
  task_20: {agent: agent_9, tick: 242}
  task_21: {agent: agent_6, tick: 182}
  task_22: {agent: agent_6, tick: 399}
  task_23: {agent: agent_1, tick: 293}
  task_24: {agent: agent_7, tick: 161}
  task_25: {agent: agent_8, tick: 279}
  task_26: {agent: agent_4, tick: 119}
  task_27: {agent: agent_2, tick: 207}
  task_28: {agent: agent_0, tick: 225}
  task_29: {agent: agent_4, tick: 304}
  task_30: {agent: agent_6, tick: 228}
  task_31: {agent: agent_5, tick: 295}
  task_32: {agent: agent_9, tick: 132}
  task_33: {agent: agent_5, tick: 400}
  task_34: {agent: agent_2, tick: 151}
  task_35: {agent: agent_5, tick: 59}
  task_36: {agent: agent_0, tick: 294}
  task_37: {agent: agent_5, tick: 148}
  task_38: {agent: agent_4, tick: 188}
  task_39: {agent: agent_9, tick: 297}
  task_40: {agent: agent_0, tick: 266}
  task_41: {agent: agent_2, tick: 251}
  task_42: {agent: agent_6, tick: 42}
  task_43: {agent: agent_7, tick: 105}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_3, tick: 212}
  task_46: {agent: agent_3, tick: 134}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 90}
  task_49: {agent: agent_8, tick: 119}
wall_time_s: 0.090819223
