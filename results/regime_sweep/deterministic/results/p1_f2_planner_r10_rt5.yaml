mission: problem_1
approach: planner
seed: 112010
makespan_ticks: 445
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 169, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 244, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 401}
  task_1: {agent: agent_1, tick: 91}
  task_2: {agent: agent_0, tick: 204}
  task_3: {agent: agent_6, tick: 71}
  task_4: {agent: agent_5, tick: 40}
  task_5: {agent: agent_4, tick: 155}
  task_6: {agent: agent_3, tick: 72}
  task_7: {agent: agent_4, tick: 421}
  task_8: {agent: agent_3, tick: 376}
  task_9: {agent: agent_7, tick: 394}
  task_10: {agent: agent_6, tick: 443}
  task_11: {agent: agent_7, tick: 69}
  task_12: {agent: agent_3, tick: 208}
  task_13: {agent: agent_5, tick: 444}
  task_14: {agent: agent_8, tick: 128}
  task_15: {agent: agent_7, tick: 352}
  task_16: {agent: agent_7, tick: 144}
  task_17: {agent: agent_0, tick: 422}
  task_18: {agent: agent_7, tick: 441}
  task_19: {agent: agent_3, tick: 299}
  task_20: {agent: agent_9, tick: 432}
  task_21: {agent: agent_6, tick: 124}
  task_22: {agent: agent_6, tick: 422}
  task_23: {agent: agent_0, tick: 438}
  task_24: {agent: agent_3, tick: 140}
  task_25: {agent: agent_8, tick: 92}
  task_26: {agent: agent_0, tick: 164}
  task_27: {agent: agent_5, tick: 333}
  task_28: {agent: agent_5, tick: 93}
  task_29: {agent: agent_4, tick: 303}
  task_30: {agent: agent_9, tick: 161}
  task_31: {agent: agent_7, tick: 101}
  task_32: {agent: agent_9, tick: 132}
  task_33: {agent: agent_6, tick: 170}
  task_34: {agent: agent_5, tick: 370}
  task_35: {agent: agent_3, tick: 102}
  task_36: {agent: agent_0, tick: 288}
  task_37: {agent: agent_0, tick: 339}
  task_38: {agent: agent_4, tick: 125}
  task_39: {agent: agent_0, tick: 69}
  task_40: {agent: agent_9, tick: 315}
  task_41: {agent: agent_5, tick: 284}
  task_42: {agent: agent_2, tick: 61}
  task_43: {agent: agent_6, tick: 327}
  task_44: {agent: agent_7, tick: 281}
  task_45: {agent: agent_3, tick: 422}
  task_46: {agent: agent_6, tick: 208}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_1, tick: 347}
  task_49: {agent: agent_7, tick: 46}
wall_time_s: 0.433377572
