mission: problem_1
approach: planner
seed: 113001
makespan_ticks: 515
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 137, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_3, tick: 331, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 392, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 489}
  task_1: {agent: agent_5, tick: 82}
  task_2: {agent: agent_9, tick: 32}
  task_3: {agent: agent_1, tick: 236}
  task_4: {agent: agent_6, tick: 35}
  task_5: {agent: agent_4, tick: 318}
  task_6: {agent: agent_2, tick: 225}
  task_7: {agent: agent_4, tick: 127}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_7, tick: 452}
  task_10: {agent: agent_2, tick: 120}
  task_11: {agent: agent_8, tick: 319}
  task_12: {agent: agent_3, tick: 466}
  task_13: {agent: agent_5, tick: 314}
  task_14: {agent: agent_7, tick: 213}
  task_15: {agent: agent_6, tick: 97}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_9, tick: 466}
  task_18: {agent: agent_7, tick: 331}
  task_19: {agent: agent_8, tick: 227}
  task_20: {agent: agent_0, tick: 311}
  task_21: {agent: agent_6, tick: 222}
  task_22: {agent: agent_2, tick: 98}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_8, tick: 514}
  task_25: {agent: agent_5, tick: 391}
  task_26: {agent: agent_4, tick: 509}
  task_27: {agent: agent_3, tick: 250}
  task_28: {agent: agent_0, tick: 73}
  task_29: {agent: agent_1, tick: 111}
  task_30: {agent: agent_9, tick: 246}
  task_31: {agent: agent_3, tick: 199}
  task_32: {agent: agent_9, tick: 93}
  task_33: {agent: agent_2, tick: 462}
  task_34: {agent: agent_3, tick: 58}
  task_35: {agent: agent_3, tick: 330}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_5, tick: 262}
  task_38: {agent: agent_4, tick: 289}
  task_39: {agent: agent_6, tick: 496}
  task_40: {agent: agent_0, tick: 194}
  task_41: {agent: agent_3, tick: 114}
  task_42: {agent: agent_9, tick: 211}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_7, tick: 486}
  task_45: {agent: agent_6, tick: 325}
  task_46: {agent: agent_6, tick: 247}
  task_47: {agent: agent_2, tick: 317}
  task_48: {agent: agent_1, tick: 312}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.35288358
