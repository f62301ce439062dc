mission: problem_1
approach: planner
seed: 112026
makespan_ticks: 480
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 85, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_5, tick: 295, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 85}
  task_1: {agent: agent_0, tick: 178}
  task_2: {agent: agent_2, tick: 60}
  task_3: {agent: agent_4, tick: 258}
  task_4: {agent: agent_2, tick: 41}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_5, tick: 233}
  task_7: {agent: agent_0, tick: 267}
  task_8: {agent: agent_2, tick: 378}
  task_9: {agent: agent_8, tick: 157}
  task_10: {agent: agent_3, tick: 416}
  task_11: {agent: agent_6, tick: 269}
  task_12: {agent: agent_2, tick: 427}
  task_13: {agent: agent_4, tick: 403}
  task_14: {agent: agent_3, tick: 241}
  task_15: {agent: agent_7, tick: 394}
  task_16: {agent: agent_7, tick: 71}
  task_17: {agent: agent_9, tick: 464}
  task_18: {agent: agent_8, tick: 204}
  task_19: {agent: agent_8, tick: 412}
  task_20: {agent: agent_9, tick: 280}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_3, tick: 394}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_5, tick: 198}
  task_25: {agent: agent_3, tick: 270}
  task_26: {agent: agent_0, tick: 447}
  task_27: {agent: agent_2, tick: 214}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_4, tick: 177}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_8, tick: 47}
  task_32: {agent: agent_0, tick: 72}
  task_33: {agent: agent_6, tick: 194}
  task_34: {agent: agent_6, tick: 413}
  task_35: {agent: agent_3, tick: 179}
  task_36: {agent: agent_5, tick: 369}
  task_37: {agent: agent_5, tick: 288}
  task_38: {agent: agent_1, tick: 235}
  task_39: {agent: agent_2, tick: 479}
  task_40: {agent: agent_9, tick: 65}
  task_41: {agent: agent_6, tick: 370}
  task_42: {agent: agent_9, tick: 208}
  task_43: {agent: agent_7, tick: 229}
  task_44: {agent: agent_5, tick: 476}
  task_45: {agent: agent_8, tick: 295}
  task_46: {agent: agent_6, tick: 84}
  task_47: {agent: agent_6, tick: 148}
  task_48: {agent: agent_1, tick: 391}
  task_49: {agent: agent_5, tick: 432}
wall_time_s: 0.256098247
