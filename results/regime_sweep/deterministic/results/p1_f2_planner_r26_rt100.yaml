mission: problem_1
approach: planner
seed: 112026
makespan_ticks: 615
tick_s: 1.0
failures:
  - {agent: agent_1, tick: 85, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 344, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 85}
  task_1: {agent: agent_4, tick: 517}
  task_2: {agent: agent_2, tick: 60}
  task_3: {agent: agent_0, tick: 262}
  task_4: {agent: agent_2, tick: 41}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_3, tick: 535}
  task_7: {agent: agent_0, tick: 608}
  task_8: {agent: agent_3, tick: 263}
  task_9: {agent: agent_8, tick: 241}
  task_10: {agent: agent_2, tick: 239}
  task_11: {agent: agent_8, tick: 495}
  task_12: {agent: agent_2, tick: 513}
  task_13: {agent: agent_4, tick: 309}
  task_14: {agent: agent_7, tick: 223}
  task_15: {agent: agent_8, tick: 322}
  task_16: {agent: agent_7, tick: 71}
  task_17: {agent: agent_9, tick: 541}
  task_18: {agent: agent_8, tick: 572}
  task_19: {agent: agent_7, tick: 515}
  task_20: {agent: agent_9, tick: 282}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_2, tick: 299}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_3, tick: 500}
  task_25: {agent: agent_7, tick: 594}
  task_26: {agent: agent_2, tick: 593}
  task_27: {agent: agent_5, tick: 483}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_5, tick: 566}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_8, tick: 47}
  task_32: {agent: agent_0, tick: 72}
  task_33: {agent: agent_5, tick: 614}
  task_34: {agent: agent_3, tick: 611}
  task_35: {agent: agent_3, tick: 461}
  task_36: {agent: agent_0, tick: 531}
  task_37: {agent: agent_4, tick: 257}
  task_38: {agent: agent_6, tick: 261}
  task_39: {agent: agent_6, tick: 324}
  task_40: {agent: agent_9, tick: 65}
  task_41: {agent: agent_5, tick: 311}
  task_42: {agent: agent_9, tick: 333}
  task_43: {agent: agent_7, tick: 321}
  task_44: {agent: agent_8, tick: 208}
  task_45: {agent: agent_3, tick: 310}
  task_46: {agent: agent_6, tick: 84}
  task_47: {agent: agent_0, tick: 301}
  task_48: {agent: agent_4, tick: 580}
  task_49: {agent: agent_8, tick: 472}
wall_time_s: 0.242829999
