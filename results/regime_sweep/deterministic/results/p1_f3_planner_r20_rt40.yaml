mission: problem_1
approach: planner
seed: 113020
makespan_ticks: 577
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 76, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 181, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 387, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 340}
  task_1: {agent: agent_3, tick: 440}
  task_2: {agent: agent_0, tick: 174}
  task_3: {agent: agent_0, tick: 361}
  task_4: {agent: agent_1, tick: 345}
  task_5: {agent: agent_4, tick: 564}
  task_6: {agent: agent_5, tick: 449}
  task_7: {agent: agent_5, tick: 305}
  task_8: {agent: agent_3, tick: 492}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_5, tick: 173}
  task_11: {agent: agent_8, tick: 76}
  task_12: {agent: agent_5, tick: 66}
  task_13: {agent: agent_5, tick: 503}
  task_14: {agent: agent_6, tick: 495}
  task_15: {agent: agent_7, tick: 499}
  task_16: {agent: agent_7, tick: 282}
  task_17: {agent: agent_9, tick: 486}
  task_18: {agent: agent_3, tick: 339}
  task_19: {agent: agent_3, tick: 575}
  task_20: {agent: agent_0, tick: 505}
  task_21: {agent: agent_3, tick: 178}
  task_22: {agent: agent_2, tick: 165}
  task_23: {agent: agent_1, tick: 260}
  task_24: {agent: agent_5, tick: 372}
  task_25: {agent: agent_6, tick: 524}
  task_26: {agent: agent_0, tick: 576}
  task_27: {agent: agent_6, tick: 298}
  task_28: {agent: agent_1, tick: 322}
  task_29: {agent: agent_1, tick: 131}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_6, tick: 373}
  task_32: {agent: agent_0, tick: 285}
  task_33: {agent: agent_3, tick: 295}
  task_34: {agent: agent_6, tick: 242}
  task_35: {agent: agent_5, tick: 334}
  task_36: {agent: agent_0, tick: 73}
  task_37: {agent: agent_5, tick: 562}
  task_38: {agent: agent_4, tick: 296}
  task_39: {agent: agent_9, tick: 312}
  task_40: {agent: agent_0, tick: 121}
  task_41: {agent: agent_6, tick: 342}
  task_42: {agent: agent_9, tick: 66}
  task_43: {agent: agent_7, tick: 383}
  task_44: {agent: agent_7, tick: 532}
  task_45: {agent: agent_7, tick: 147}
  task_46: {agent: agent_3, tick: 247}
  task_47: {agent: agent_9, tick: 152}
  task_48: {agent: agent_4, tick: 525}
  task_49: {agent: agent_7, tick: 574}
wall_time_s: 0.348335199
