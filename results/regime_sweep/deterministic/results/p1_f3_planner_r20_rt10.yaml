mission: problem_1
approach: planner
seed: 113020
makespan_ticks: 487
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 76, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 151, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 327, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 280}
  task_1: {agent: agent_3, tick: 350}
  task_2: {agent: agent_0, tick: 144}
  task_3: {agent: agent_0, tick: 301}
  task_4: {agent: agent_1, tick: 285}
  task_5: {agent: agent_4, tick: 474}
  task_6: {agent: agent_5, tick: 359}
  task_7: {agent: agent_5, tick: 245}
  task_8: {agent: agent_3, tick: 402}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_5, tick: 143}
  task_11: {agent: agent_8, tick: 76}
  task_12: {agent: agent_5, tick: 66}
  task_13: {agent: agent_5, tick: 413}
  task_14: {agent: agent_6, tick: 405}
  task_15: {agent: agent_7, tick: 409}
  task_16: {agent: agent_7, tick: 222}
  task_17: {agent: agent_9, tick: 396}
  task_18: {agent: agent_3, tick: 279}
  task_19: {agent: agent_3, tick: 485}
  task_20: {agent: agent_0, tick: 415}
  task_21: {agent: agent_3, tick: 148}
  task_22: {agent: agent_2, tick: 135}
  task_23: {agent: agent_1, tick: 200}
  task_24: {agent: agent_5, tick: 312}
  task_25: {agent: agent_6, tick: 434}
  task_26: {agent: agent_0, tick: 486}
  task_27: {agent: agent_6, tick: 238}
  task_28: {agent: agent_1, tick: 262}
  task_29: {agent: agent_1, tick: 101}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_6, tick: 313}
  task_32: {agent: agent_0, tick: 225}
  task_33: {agent: agent_3, tick: 235}
  task_34: {agent: agent_6, tick: 182}
  task_35: {agent: agent_5, tick: 274}
  task_36: {agent: agent_0, tick: 73}
  task_37: {agent: agent_5, tick: 472}
  task_38: {agent: agent_4, tick: 236}
  task_39: {agent: agent_9, tick: 252}
  task_40: {agent: agent_0, tick: 91}
  task_41: {agent: agent_6, tick: 282}
  task_42: {agent: agent_9, tick: 66}
  task_43: {agent: agent_7, tick: 323}
  task_44: {agent: agent_7, tick: 442}
  task_45: {agent: agent_7, tick: 117}
  task_46: {agent: agent_3, tick: 187}
  task_47: {agent: agent_9, tick: 122}
  task_48: {agent: agent_4, tick: 435}
  task_49: {agent: agent_7, tick: 484}
wall_time_s: 0.335727845
