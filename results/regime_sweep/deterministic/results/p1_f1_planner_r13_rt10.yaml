mission: problem_1
approach: planner
seed: 111013
makespan_ticks: 356
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 130, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 275}
  task_1: {agent: agent_3, tick: 355}
  task_2: {agent: agent_9, tick: 249}
  task_3: {agent: agent_1, tick: 354}
  task_4: {agent: agent_6, tick: 352}
  task_5: {agent: agent_5, tick: 346}
  task_6: {agent: agent_3, tick: 216}
  task_7: {agent: agent_0, tick: 190}
  task_8: {agent: agent_3, tick: 334}
  task_9: {agent: agent_8, tick: 205}
  task_10: {agent: agent_6, tick: 240}
  task_11: {agent: agent_8, tick: 65}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_4, tick: 71}
  task_14: {agent: agent_7, tick: 284}
  task_15: {agent: agent_8, tick: 345}
  task_16: {agent: agent_7, tick: 355}
  task_17: {agent: agent_2, tick: 304}
  task_18: {agent: agent_8, tick: 252}
  task_19: {agent: agent_7, tick: 211}
  task_20: {agent: agent_9, tick: 336}
  task_21: {agent: agent_5, tick: 280}
  task_22: {agent: agent_6, tick: 219}
  task_23: {agent: agent_2, tick: 321}
  task_24: {agent: agent_3, tick: 265}
  task_25: {agent: agent_7, tick: 313}
  task_26: {agent: agent_1, tick: 273}
  task_27: {agent: agent_3, tick: 81}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_5, tick: 214}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_8, tick: 47}
  task_32: {agent: agent_9, tick: 225}
  task_33: {agent: agent_5, tick: 65}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 113}
  task_36: {agent: agent_3, tick: 166}
  task_37: {agent: agent_6, tick: 320}
  task_38: {agent: agent_1, tick: 195}
  task_39: {agent: agent_2, tick: 101}
  task_40: {agent: agent_0, tick: 64}
  task_41: {agent: agent_2, tick: 254}
  task_42: {agent: agent_9, tick: 111}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_8, tick: 172}
  task_45: {agent: agent_6, tick: 63}
  task_46: {agent: agent_5, tick: 305}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 350}
  task_49: {agent: agent_5, tick: 160}
wall_time_s: 0.274272685
