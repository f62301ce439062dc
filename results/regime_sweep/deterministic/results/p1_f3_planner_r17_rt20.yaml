mission: problem_1
approach: planner
seed: 113017
makespan_ticks: 497
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 146, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 257, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 394, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 229}
  task_1: {agent: agent_1, tick: 130}
  task_2: {agent: agent_9, tick: 205}
  task_3: {agent: agent_0, tick: 247}
  task_4: {agent: agent_5, tick: 496}
  task_5: {agent: agent_0, tick: 52}
  task_6: {agent: agent_2, tick: 120}
  task_7: {agent: agent_1, tick: 464}
  task_8: {agent: agent_5, tick: 223}
  task_9: {agent: agent_7, tick: 316}
  task_10: {agent: agent_3, tick: 326}
  task_11: {agent: agent_8, tick: 325}
  task_12: {agent: agent_6, tick: 222}
  task_13: {agent: agent_3, tick: 448}
  task_14: {agent: agent_8, tick: 193}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_7, tick: 132}
  task_17: {agent: agent_2, tick: 363}
  task_18: {agent: agent_7, tick: 468}
  task_19: {agent: agent_6, tick: 103}
  task_20: {agent: agent_9, tick: 470}
  task_21: {agent: agent_6, tick: 368}
  task_22: {agent: agent_3, tick: 386}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_3, tick: 98}
  task_25: {agent: agent_8, tick: 222}
  task_26: {agent: agent_1, tick: 332}
  task_27: {agent: agent_2, tick: 229}
  task_28: {agent: agent_5, tick: 342}
  task_29: {agent: agent_6, tick: 429}
  task_30: {agent: agent_2, tick: 69}
  task_31: {agent: agent_8, tick: 47}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 477}
  task_34: {agent: agent_2, tick: 439}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_3, tick: 492}
  task_37: {agent: agent_5, tick: 464}
  task_38: {agent: agent_5, tick: 60}
  task_39: {agent: agent_9, tick: 331}
  task_40: {agent: agent_2, tick: 475}
  task_41: {agent: agent_2, tick: 312}
  task_42: {agent: agent_0, tick: 98}
  task_43: {agent: agent_3, tick: 217}
  task_44: {agent: agent_7, tick: 233}
  task_45: {agent: agent_5, tick: 112}
  task_46: {agent: agent_7, tick: 377}
  task_47: {agent: agent_6, tick: 318}
  task_48: {agent: agent_4, tick: 118}
  task_49: {agent: agent_8, tick: 89}
wall_time_s: 0.328692087
