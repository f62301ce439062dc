mission: problem_1
approach: planner
seed: 111016
makespan_ticks: 468
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 114, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 398}
  task_1: {agent: agent_1, tick: 280}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_5, tick: 334}
  task_4: {agent: agent_4, tick: 38}
  task_5: {agent: agent_1, tick: 248}
  task_6: {agent: agent_2, tick: 339}
  task_7: {agent: agent_4, tick: 463}
  task_8: {agent: agent_2, tick: 459}
  task_9: {agent: agent_7, tick: 113}
  task_10: {agent: agent_3, tick: 69}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_2, tick: 401}
  task_13: {agent: agent_0, tick: 244}
  task_14: {agent: agent_7, tick: 337}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_8, tick: 464}
  task_17: {agent: agent_2, tick: 100}
  task_18: {agent: agent_5, tick: 379}
  task_19: {agent: agent_8, tick: 382}
  task_20: {agent: agent_0, tick: 410}
  task_21: {agent: agent_5, tick: 264}
  task_22: {agent: agent_6, tick: 334}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_6, tick: 78}
  task_25: {agent: agent_7, tick: 366}
  task_26: {agent: agent_4, tick: 377}
  task_27: {agent: agent_3, tick: 311}
  task_28: {agent: agent_4, tick: 91}
  task_29: {agent: agent_5, tick: 400}
  task_30: {agent: agent_6, tick: 400}
  task_31: {agent: agent_8, tick: 57}
  task_32: {agent: agent_6, tick: 467}
  task_33: {agent: agent_5, tick: 447}
  task_34: {agent: agent_2, tick: 256}
  task_35: {agent: agent_6, tick: 248}
  task_36: {agent: agent_0, tick: 93}
  task_37: {agent: agent_0, tick: 303}
  task_38: {agent: agent_4, tick: 299}
  task_39: {agent: agent_0, tick: 464}
  task_40: {agent: agent_2, tick: 292}
  task_41: {agent: agent_3, tick: 355}
  task_42: {agent: agent_9, tick: 111}
  task_43: {agent: agent_8, tick: 293}
  task_44: {agent: agent_7, tick: 248}
  task_45: {agent: agent_5, tick: 58}
  task_46: {agent: agent_3, tick: 461}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_1, tick: 343}
  task_49: {agent: agent_7, tick: 464}
wall_time_s: 0.173728221
