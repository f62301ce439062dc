mission: problem_1
approach: planner
seed: 111009
makespan_ticks: 417
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 110, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 315}
  task_1: {agent: agent_2, tick: 85}
  task_2: {agent: agent_9, tick: 241}
  task_3: {agent: agent_1, tick: 413}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_4, tick: 215}
  task_6: {agent: agent_2, tick: 226}
  task_7: {agent: agent_3, tick: 224}
  task_8: {agent: agent_5, tick: 263}
  task_9: {agent: agent_7, tick: 290}
  task_10: {agent: agent_6, tick: 403}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_4, tick: 416}
  task_14: {agent: agent_6, tick: 323}
  task_15: {agent: agent_8, tick: 247}
  task_16: {agent: agent_7, tick: 363}
  task_17: {agent: agent_2, tick: 410}
  task_18: {agent: agent_7, tick: 49}
  task_19: {agent: agent_3, tick: 415}
  task_20: {agent: agent_0, tick: 74}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_6, tick: 381}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_3, tick: 274}
  task_25: {agent: agent_7, tick: 411}
  task_26: {agent: agent_1, tick: 332}
  task_27: {agent: agent_5, tick: 408}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_6, tick: 48}
  task_30: {agent: agent_6, tick: 245}
  task_31: {agent: agent_7, tick: 230}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 95}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 306}
  task_36: {agent: agent_3, tick: 82}
  task_37: {agent: agent_2, tick: 281}
  task_38: {agent: agent_4, tick: 270}
  task_39: {agent: agent_9, tick: 391}
  task_40: {agent: agent_9, tick: 289}
  task_41: {agent: agent_2, tick: 359}
  task_42: {agent: agent_9, tick: 204}
  task_43: {agent: agent_8, tick: 317}
  task_44: {agent: agent_7, tick: 92}
  task_45: {agent: agent_3, tick: 336}
  task_46: {agent: agent_8, tick: 387}
  task_47: {agent: agent_6, tick: 192}
  task_48: {agent: agent_1, tick: 270}
  task_49: {agent: agent_8, tick: 58}
wall_time_s: 0.169318972
