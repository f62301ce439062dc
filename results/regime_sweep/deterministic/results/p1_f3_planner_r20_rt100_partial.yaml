mission: problem_1
approach: planner
seed: 113020
makespan_ticks: 679
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 76, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_2, tick: 276, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_2, tick: 447, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 582}
  task_1: {agent: agent_0, tick: 611}
  task_2: {agent: agent_9, tick: 447}
  task_3: {agent: agent_4, tick: 663}
  task_4: {agent: agent_6, tick: 599}
  task_5: {agent: agent_4, tick: 581}
  task_6: {agent: agent_6, tick: 415}
  task_7: {agent: agent_4, tick: 226}
  task_8: {agent: agent_5, tick: 270}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_2, tick: 247}
  task_11: {agent: agent_8, tick: 76}
  task_12: {agent: agent_5, tick: 66}
  task_13: {agent: agent_2, tick: 622}
  task_14: {agent: agent_8, tick: 617}
  task_15: {agent: agent_6, tick: 661}
  task_16: {agent: agent_8, tick: 436}
  task_17: {agent: agent_9, tick: 631}
  task_18: {agent: agent_3, tick: 203}
  task_19: {agent: agent_7, tick: 426}
  task_20: {agent: agent_0, tick: 432}
  task_21: {agent: agent_5, tick: 448}
  task_22: {agent: agent_2, tick: 225}
  task_23: {agent: agent_3, tick: 393}
  task_24: {agent: agent_7, tick: 673}
  task_25: {agent: agent_8, tick: 581}
  task_26: {agent: agent_1, tick: 441}
  task_27: {agent: agent_3, tick: 628}
  task_28: {agent: agent_1, tick: 673}
  task_29: {agent: agent_1, tick: 596}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_8, tick: 206}
  task_32: {agent: agent_9, tick: 423}
  task_33: {agent: agent_5, tick: 620}
  task_34: {agent: agent_2, tick: 441}
  task_35: {agent: agent_5, tick: 200}
  task_36: {agent: agent_0, tick: 73}
  task_37: {agent: agent_0, tick: 225}
  task_38: {agent: agent_4, tick: 439}
  task_39: {agent: agent_0, tick: 674}
  task_40: {agent: agent_6, tick: 213}
  task_41: {agent: agent_3, tick: 672}
  task_42: {agent: agent_9, tick: 66}
  task_43: {agent: agent_7, tick: 617}
  task_44: {agent: agent_5, tick: 678}
  task_45: {agent: agent_7, tick: 207}
  task_46: {agent: agent_5, tick: 571}
  task_47: {agent: agent_9, tick: 212}
  task_48: {agent: agent_1, tick: 271}
  task_49: {agent: agent_3, tick: 261}
wall_time_s: 0.36495163
