mission: problem_1
approach: planner
seed: 111015
makespan_ticks: 458
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 85, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 402}
  task_1: {agent: agent_5, tick: 330}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_4, tick: 428}
  task_4: {agent: agent_1, tick: 453}
  task_5: {agent: agent_0, tick: 350}
  task_6: {agent: agent_6, tick: 370}
  task_7: {agent: agent_0, tick: 271}
  task_8: {agent: agent_5, tick: 308}
  task_9: {agent: agent_3, tick: 232}
  task_10: {agent: agent_5, tick: 454}
  task_11: {agent: agent_3, tick: 81}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_8, tick: 370}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_3, tick: 449}
  task_17: {agent: agent_9, tick: 402}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_8, tick: 297}
  task_20: {agent: agent_0, tick: 74}
  task_21: {agent: agent_6, tick: 274}
  task_22: {agent: agent_6, tick: 449}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_5, tick: 398}
  task_25: {agent: agent_8, tick: 400}
  task_26: {agent: agent_5, tick: 252}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 246}
  task_29: {agent: agent_1, tick: 410}
  task_30: {agent: agent_6, tick: 320}
  task_31: {agent: agent_3, tick: 364}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 215}
  task_34: {agent: agent_3, tick: 315}
  task_35: {agent: agent_2, tick: 84}
  task_36: {agent: agent_1, tick: 223}
  task_37: {agent: agent_4, tick: 313}
  task_38: {agent: agent_1, tick: 345}
  task_39: {agent: agent_0, tick: 457}
  task_40: {agent: agent_9, tick: 457}
  task_41: {agent: agent_3, tick: 408}
  task_42: {agent: agent_9, tick: 241}
  task_43: {agent: agent_7, tick: 391}
  task_44: {agent: agent_7, tick: 312}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_7, tick: 250}
  task_47: {agent: agent_9, tick: 290}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_7, tick: 449}
wall_time_s: 0.350348125
