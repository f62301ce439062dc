mission: problem_1
approach: adaptive
seed: 113003
makespan_ticks: 398
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 123, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_7, tick: 201, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_9, tick: 253, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 3}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 219}
  task_1: {agent: agent_2, tick: 211}
  task_2: {agent: agent_9, tick: 216}
  task_3: {agent: agent_1, tick: 238}
  task_4: {agent: agent_4, tick: 78}
  task_5: {agent: agent_4, tick: 305}
  task_6: {agent: agent_2, tick: 43}
  task_7: {agent: agent_0, tick: 152}
  task_8: {agent: agent_2, tick: 190}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_5, tick: 397}
  task_11: {agent: agent_3, tick: 267}
  task_12: {agent: agent_5, tick: 211}
  task_13: {agent: agent_1, tick: 105}
  task_14: {agent: agent_8, tick: 252}
  task_15: {agent: agent_8, tick: 140}
  task_16: {agent: agent_8, tick: 201}
  task_17: {agent: agent_0, tick: 266}
  task_18: {agent: agent_7, tick: 107}
  task_19: {agent: agent_5, tick: 280}
  task_20: {agent: agent_9, tick: 100}
  task_21: {agent: agent_2, tick: 319}
  task_22: {agent: agent_5, tick: 375}
  task_23: {agent: agent_3, tick: 244}
  task_24: {agent: agent_5, tick: 161}
  task_25: {agent: agent_8, tick: 281}
  task_26: {agent: agent_2, tick: 134}
  task_27: {agent: agent_3, tick: 81}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_1, tick: 275}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_3, tick: 115}
  task_32: {agent: agent_2, tick: 394}
  task_33: {agent: agent_6, tick: 61}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 122}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_0, tick: 85}
  task_38: {agent: agent_4, tick: 275}
  task_39: {agent: agent_9, tick: 154}
  task_40: {agent: agent_0, tick: 183}
  task_41: {agent: agent_3, tick: 159}
  task_42: {agent: agent_2, tick: 255}
  task_43: {agent: agent_5, tick: 86}
  task_44: {agent: agent_8, tick: 69}
  task_45: {agent: agent_7, tick: 198}
  task_46: {agent: agent_7, tick: 53}
  task_47: {agent: agent_6, tick: 99}
  task_48: {agent: agent_4, tick: 164}
  task_49: {agent: agent_3, tick: 210}
wall_time_s: 0.090957102
