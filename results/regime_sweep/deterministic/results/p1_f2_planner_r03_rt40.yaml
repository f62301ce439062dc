mission: problem_1
approach: planner
seed: 112003
makespan_ticks: 514
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 87, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 218, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 179}
  task_1: {agent: agent_5, tick: 24}
  task_2: {agent: agent_2, tick: 38}
  task_3: {agent: agent_1, tick: 418}
  task_4: {agent: agent_0, tick: 410}
  task_5: {agent: agent_1, tick: 462}
  task_6: {agent: agent_2, tick: 292}
  task_7: {agent: agent_1, tick: 197}
  task_8: {agent: agent_5, tick: 75}
  task_9: {agent: agent_8, tick: 359}
  task_10: {agent: agent_3, tick: 441}
  task_11: {agent: agent_7, tick: 207}
  task_12: {agent: agent_2, tick: 373}
  task_13: {agent: agent_3, tick: 70}
  task_14: {agent: agent_8, tick: 484}
  task_15: {agent: agent_8, tick: 317}
  task_16: {agent: agent_8, tick: 433}
  task_17: {agent: agent_6, tick: 173}
  task_18: {agent: agent_5, tick: 437}
  task_19: {agent: agent_7, tick: 452}
  task_20: {agent: agent_9, tick: 208}
  task_21: {agent: agent_5, tick: 389}
  task_22: {agent: agent_3, tick: 501}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 381}
  task_25: {agent: agent_3, tick: 160}
  task_26: {agent: agent_5, tick: 207}
  task_27: {agent: agent_3, tick: 335}
  task_28: {agent: agent_1, tick: 315}
  task_29: {agent: agent_5, tick: 458}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_7, tick: 280}
  task_32: {agent: agent_0, tick: 387}
  task_33: {agent: agent_5, tick: 331}
  task_34: {agent: agent_3, tick: 279}
  task_35: {agent: agent_2, tick: 322}
  task_36: {agent: agent_3, tick: 392}
  task_37: {agent: agent_0, tick: 473}
  task_38: {agent: agent_0, tick: 185}
  task_39: {agent: agent_9, tick: 422}
  task_40: {agent: agent_0, tick: 491}
  task_41: {agent: agent_2, tick: 489}
  task_42: {agent: agent_0, tick: 311}
  task_43: {agent: agent_8, tick: 178}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 513}
  task_46: {agent: agent_7, tick: 83}
  task_47: {agent: agent_9, tick: 330}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.997631705
