mission: problem_1
approach: planner
seed: 112004
makespan_ticks: 416
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 78, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_5, tick: 186, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 145}
  task_1: {agent: agent_6, tick: 68}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_1, tick: 283}
  task_4: {agent: agent_0, tick: 36}
  task_5: {agent: agent_4, tick: 346}
  task_6: {agent: agent_5, tick: 398}
  task_7: {agent: agent_2, tick: 174}
  task_8: {agent: agent_5, tick: 157}
  task_9: {agent: agent_3, tick: 156}
  task_10: {agent: agent_5, tick: 338}
  task_11: {agent: agent_8, tick: 128}
  task_12: {agent: agent_3, tick: 338}
  task_13: {agent: agent_2, tick: 237}
  task_14: {agent: agent_8, tick: 384}
  task_15: {agent: agent_7, tick: 311}
  task_16: {agent: agent_7, tick: 71}
  task_17: {agent: agent_9, tick: 241}
  task_18: {agent: agent_7, tick: 372}
  task_19: {agent: agent_3, tick: 408}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_6, tick: 167}
  task_22: {agent: agent_5, tick: 316}
  task_23: {agent: agent_1, tick: 401}
  task_24: {agent: agent_8, tick: 321}
  task_25: {agent: agent_8, tick: 413}
  task_26: {agent: agent_4, tick: 165}
  task_27: {agent: agent_2, tick: 406}
  task_28: {agent: agent_1, tick: 362}
  task_29: {agent: agent_4, tick: 405}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_6, tick: 348}
  task_32: {agent: agent_0, tick: 181}
  task_33: {agent: agent_6, tick: 251}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 230}
  task_36: {agent: agent_2, tick: 336}
  task_37: {agent: agent_2, tick: 296}
  task_38: {agent: agent_4, tick: 317}
  task_39: {agent: agent_9, tick: 372}
  task_40: {agent: agent_0, tick: 247}
  task_41: {agent: agent_6, tick: 393}
  task_42: {agent: agent_9, tick: 122}
  task_43: {agent: agent_8, tick: 265}
  task_44: {agent: agent_8, tick: 67}
  task_45: {agent: agent_3, tick: 288}
  task_46: {agent: agent_7, tick: 415}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 252}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.410283585
