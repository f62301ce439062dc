mission: problem_1
approach: planner
seed: 112004
makespan_ticks: 436
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 78, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_5, tick: 196, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 155}
  task_1: {agent: agent_6, tick: 68}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_1, tick: 303}
  task_4: {agent: agent_0, tick: 36}
  task_5: {agent: agent_4, tick: 366}
  task_6: {agent: agent_5, tick: 418}
  task_7: {agent: agent_2, tick: 184}
  task_8: {agent: agent_5, tick: 167}
  task_9: {agent: agent_3, tick: 166}
  task_10: {agent: agent_5, tick: 358}
  task_11: {agent: agent_8, tick: 138}
  task_12: {agent: agent_3, tick: 358}
  task_13: {agent: agent_2, tick: 257}
  task_14: {agent: agent_8, tick: 404}
  task_15: {agent: agent_7, tick: 331}
  task_16: {agent: agent_7, tick: 71}
  task_17: {agent: agent_9, tick: 261}
  task_18: {agent: agent_7, tick: 392}
  task_19: {agent: agent_3, tick: 428}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_6, tick: 177}
  task_22: {agent: agent_5, tick: 336}
  task_23: {agent: agent_1, tick: 421}
  task_24: {agent: agent_8, tick: 341}
  task_25: {agent: agent_8, tick: 433}
  task_26: {agent: agent_4, tick: 175}
  task_27: {agent: agent_2, tick: 426}
  task_28: {agent: agent_1, tick: 382}
  task_29: {agent: agent_4, tick: 425}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_6, tick: 368}
  task_32: {agent: agent_0, tick: 191}
  task_33: {agent: agent_6, tick: 271}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 250}
  task_36: {agent: agent_2, tick: 356}
  task_37: {agent: agent_2, tick: 316}
  task_38: {agent: agent_4, tick: 337}
  task_39: {agent: agent_9, tick: 392}
  task_40: {agent: agent_0, tick: 267}
  task_41: {agent: agent_6, tick: 413}
  task_42: {agent: agent_9, tick: 132}
  task_43: {agent: agent_8, tick: 285}
  task_44: {agent: agent_8, tick: 67}
  task_45: {agent: agent_3, tick: 308}
  task_46: {agent: agent_7, tick: 435}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 272}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.272531302
