mission: problem_1
approach: planner
seed: 113025
makespan_ticks: 756
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 97, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 344, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 528, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 755}
  task_1: {agent: agent_1, tick: 705}
  task_2: {agent: agent_2, tick: 333}
  task_3: {agent: agent_1, tick: 282}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_4, tick: 241}
  task_6: {agent: agent_5, tick: 252}
  task_7: {agent: agent_4, tick: 700}
  task_8: {agent: agent_2, tick: 240}
  task_9: {agent: agent_6, tick: 83}
  task_10: {agent: agent_5, tick: 455}
  task_11: {agent: agent_7, tick: 47}
  task_12: {agent: agent_2, tick: 289}
  task_13: {agent: agent_4, tick: 753}
  task_14: {agent: agent_8, tick: 87}
  task_15: {agent: agent_7, tick: 687}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_0, tick: 693}
  task_18: {agent: agent_7, tick: 748}
  task_19: {agent: agent_8, tick: 680}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_5, tick: 717}
  task_22: {agent: agent_5, tick: 332}
  task_23: {agent: agent_0, tick: 709}
  task_24: {agent: agent_8, tick: 511}
  task_25: {agent: agent_8, tick: 215}
  task_26: {agent: agent_1, tick: 683}
  task_27: {agent: agent_6, tick: 313}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_4, tick: 76}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_7, tick: 79}
  task_32: {agent: agent_9, tick: 308}
  task_33: {agent: agent_2, tick: 506}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 517}
  task_36: {agent: agent_4, tick: 497}
  task_37: {agent: agent_0, tick: 293}
  task_38: {agent: agent_0, tick: 76}
  task_39: {agent: agent_9, tick: 664}
  task_40: {agent: agent_0, tick: 511}
  task_41: {agent: agent_6, tick: 265}
  task_42: {agent: agent_9, tick: 231}
  task_43: {agent: agent_8, tick: 327}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_7, tick: 321}
  task_46: {agent: agent_5, tick: 742}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_1, tick: 500}
  task_49: {agent: agent_7, tick: 219}
wall_time_s: 0.430412746
