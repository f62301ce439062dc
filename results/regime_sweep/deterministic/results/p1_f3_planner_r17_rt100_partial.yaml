mission: problem_1
approach: planner
seed: 113017
makespan_ticks: 719
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 146, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 312, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_5, tick: 461, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 596}
  task_1: {agent: agent_1, tick: 130}
  task_2: {agent: agent_9, tick: 653}
  task_3: {agent: agent_4, tick: 675}
  task_4: {agent: agent_1, tick: 434}
  task_5: {agent: agent_0, tick: 52}
  task_6: {agent: agent_2, tick: 120}
  task_7: {agent: agent_3, tick: 313}
  task_8: {agent: agent_5, tick: 455}
  task_9: {agent: agent_7, tick: 710}
  task_10: {agent: agent_3, tick: 461}
  task_11: {agent: agent_6, tick: 578}
  task_12: {agent: agent_5, tick: 280}
  task_13: {agent: agent_3, tick: 648}
  task_14: {agent: agent_8, tick: 273}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_7, tick: 132}
  task_17: {agent: agent_6, tick: 624}
  task_18: {agent: agent_8, tick: 707}
  task_19: {agent: agent_6, tick: 103}
  task_20: {agent: agent_9, tick: 302}
  task_21: {agent: agent_5, tick: 705}
  task_22: {agent: agent_3, tick: 710}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_3, tick: 98}
  task_25: {agent: agent_3, tick: 592}
  task_26: {agent: agent_4, tick: 301}
  task_27: {agent: agent_2, tick: 704}
  task_28: {agent: agent_1, tick: 675}
  task_29: {agent: agent_1, tick: 598}
  task_30: {agent: agent_2, tick: 69}
  task_31: {agent: agent_8, tick: 47}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 647}
  task_34: {agent: agent_6, tick: 718}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_0, tick: 695}
  task_37: {agent: agent_2, tick: 630}
  task_38: {agent: agent_5, tick: 60}
  task_39: {agent: agent_9, tick: 590}
  task_40: {agent: agent_9, tick: 701}
  task_41: {agent: agent_6, tick: 676}
  task_42: {agent: agent_0, tick: 98}
  task_43: {agent: agent_7, tick: 651}
  task_44: {agent: agent_8, tick: 596}
  task_45: {agent: agent_5, tick: 112}
  task_46: {agent: agent_8, tick: 653}
  task_47: {agent: agent_0, tick: 296}
  task_48: {agent: agent_4, tick: 118}
  task_49: {agent: agent_8, tick: 89}
wall_time_s: 0.334213943
