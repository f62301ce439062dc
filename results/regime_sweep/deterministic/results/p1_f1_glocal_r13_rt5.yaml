mission: problem_1
approach: glocal
seed: 111013
makespan_ticks: 417
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 130, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 360}
  task_1: {agent: agent_1, tick: 309}
  task_2: {agent: agent_9, tick: 293}
  task_3: {agent: agent_5, tick: 258}
  task_4: {agent: agent_5, tick: 168}
  task_5: {agent: agent_1, tick: 151}
  task_6: {agent: agent_6, tick: 148}
  task_7: {agent: agent_0, tick: 140}
  task_8: {agent: agent_2, tick: 172}
  task_9: {agent: agent_6, tick: 222}
  task_10: {agent: agent_3, tick: 263}
  task_11: {agent: agent_8, tick: 65}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_4, tick: 71}
  task_14: {agent: agent_3, tick: 182}
  task_15: {agent: agent_8, tick: 156}
  task_16: {agent: agent_7, tick: 286}
  task_17: {agent: agent_0, tick: 295}
  task_18: {agent: agent_6, tick: 291}
  task_19: {agent: agent_7, tick: 204}
  task_20: {agent: agent_9, tick: 184}
  task_21: {agent: agent_5, tick: 311}
  task_22: {agent: agent_3, tick: 241}
  task_23: {agent: agent_0, tick: 257}
  task_24: {agent: agent_7, tick: 133}
  task_25: {agent: agent_3, tick: 296}
  task_26: {agent: agent_1, tick: 288}
  task_27: {agent: agent_3, tick: 81}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_6, tick: 258}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_8, tick: 47}
  task_32: {agent: agent_9, tick: 269}
  task_33: {agent: agent_5, tick: 65}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 113}
  task_36: {agent: agent_3, tick: 138}
  task_37: {agent: agent_0, tick: 194}
  task_38: {agent: agent_1, tick: 416}
  task_39: {agent: agent_2, tick: 101}
  task_40: {agent: agent_0, tick: 64}
  task_41: {agent: agent_2, tick: 287}
  task_42: {agent: agent_9, tick: 111}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_8, tick: 282}
  task_45: {agent: agent_6, tick: 63}
  task_46: {agent: agent_8, tick: 220}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_1, tick: 225}
  task_49: {agent: agent_5, tick: 139}
wall_time_s: 0.133504321
