mission: problem_1
approach: planner
seed: 112002
makespan_ticks: 557
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 114, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_5, tick: 291, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 109}
  task_1: {agent: agent_5, tick: 269}
  task_2: {agent: agent_9, tick: 53}
  task_3: {agent: agent_4, tick: 472}
  task_4: {agent: agent_4, tick: 78}
  task_5: {agent: agent_0, tick: 105}
  task_6: {agent: agent_6, tick: 500}
  task_7: {agent: agent_1, tick: 264}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_6, tick: 549}
  task_11: {agent: agent_3, tick: 101}
  task_12: {agent: agent_6, tick: 431}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_7, tick: 507}
  task_15: {agent: agent_8, tick: 495}
  task_16: {agent: agent_8, tick: 556}
  task_17: {agent: agent_9, tick: 556}
  task_18: {agent: agent_8, tick: 82}
  task_19: {agent: agent_7, tick: 285}
  task_20: {agent: agent_0, tick: 286}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_3, tick: 538}
  task_23: {agent: agent_3, tick: 78}
  task_24: {agent: agent_7, tick: 444}
  task_25: {agent: agent_7, tick: 536}
  task_26: {agent: agent_4, tick: 549}
  task_27: {agent: agent_3, tick: 430}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_1, tick: 447}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_8, tick: 274}
  task_32: {agent: agent_9, tick: 114}
  task_33: {agent: agent_5, tick: 108}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 465}
  task_36: {agent: agent_0, tick: 545}
  task_37: {agent: agent_1, tick: 548}
  task_38: {agent: agent_0, tick: 76}
  task_39: {agent: agent_0, tick: 438}
  task_40: {agent: agent_0, tick: 516}
  task_41: {agent: agent_3, tick: 263}
  task_42: {agent: agent_9, tick: 276}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_6, tick: 99}
  task_45: {agent: agent_6, tick: 282}
  task_46: {agent: agent_6, tick: 38}
  task_47: {agent: agent_9, tick: 443}
  task_48: {agent: agent_4, tick: 270}
  task_49: {agent: agent_8, tick: 414}
wall_time_s: 0.32176612
