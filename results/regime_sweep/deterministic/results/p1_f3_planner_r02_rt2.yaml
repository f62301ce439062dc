mission: problem_1
approach: planner
seed: 113002
makespan_ticks: 489
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 93, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 173, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 360, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 147}
  task_1: {agent: agent_0, tick: 27}
  task_2: {agent: agent_6, tick: 138}
  task_3: {agent: agent_0, tick: 353}
  task_4: {agent: agent_4, tick: 38}
  task_5: {agent: agent_3, tick: 488}
  task_6: {agent: agent_5, tick: 93}
  task_7: {agent: agent_4, tick: 205}
  task_8: {agent: agent_6, tick: 103}
  task_9: {agent: agent_3, tick: 140}
  task_10: {agent: agent_2, tick: 196}
  task_11: {agent: agent_3, tick: 40}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_4, tick: 258}
  task_14: {agent: agent_7, tick: 318}
  task_15: {agent: agent_8, tick: 359}
  task_16: {agent: agent_7, tick: 235}
  task_17: {agent: agent_9, tick: 371}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_7, tick: 421}
  task_20: {agent: agent_9, tick: 256}
  task_21: {agent: agent_3, tick: 445}
  task_22: {agent: agent_2, tick: 256}
  task_23: {agent: agent_6, tick: 487}
  task_24: {agent: agent_8, tick: 187}
  task_25: {agent: agent_7, tick: 282}
  task_26: {agent: agent_4, tick: 119}
  task_27: {agent: agent_6, tick: 399}
  task_28: {agent: agent_3, tick: 219}
  task_29: {agent: agent_3, tick: 276}
  task_30: {agent: agent_2, tick: 322}
  task_31: {agent: agent_8, tick: 445}
  task_32: {agent: agent_2, tick: 446}
  task_33: {agent: agent_3, tick: 324}
  task_34: {agent: agent_6, tick: 436}
  task_35: {agent: agent_5, tick: 59}
  task_36: {agent: agent_4, tick: 302}
  task_37: {agent: agent_1, tick: 149}
  task_38: {agent: agent_4, tick: 424}
  task_39: {agent: agent_0, tick: 237}
  task_40: {agent: agent_9, tick: 426}
  task_41: {agent: agent_6, tick: 350}
  task_42: {agent: agent_6, tick: 42}
  task_43: {agent: agent_7, tick: 105}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 249}
  task_46: {agent: agent_6, tick: 226}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 90}
  task_49: {agent: agent_8, tick: 401}
wall_time_s: 0.321941259
