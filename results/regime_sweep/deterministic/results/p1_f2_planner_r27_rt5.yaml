mission: problem_1
approach: planner
seed: 112027
makespan_ticks: 394
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 96, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_7, tick: 304, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 256}
  task_1: {agent: agent_1, tick: 142}
  task_2: {agent: agent_0, tick: 137}
  task_3: {agent: agent_4, tick: 265}
  task_4: {agent: agent_0, tick: 152}
  task_5: {agent: agent_2, tick: 295}
  task_6: {agent: agent_5, tick: 131}
  task_7: {agent: agent_4, tick: 151}
  task_8: {agent: agent_6, tick: 64}
  task_9: {agent: agent_7, tick: 59}
  task_10: {agent: agent_5, tick: 255}
  task_11: {agent: agent_3, tick: 93}
  task_12: {agent: agent_2, tick: 196}
  task_13: {agent: agent_5, tick: 185}
  task_14: {agent: agent_6, tick: 216}
  task_15: {agent: agent_3, tick: 188}
  task_16: {agent: agent_6, tick: 255}
  task_17: {agent: agent_0, tick: 304}
  task_18: {agent: agent_3, tick: 248}
  task_19: {agent: agent_7, tick: 236}
  task_20: {agent: agent_9, tick: 284}
  task_21: {agent: agent_2, tick: 86}
  task_22: {agent: agent_6, tick: 187}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 294}
  task_25: {agent: agent_5, tick: 224}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_6, tick: 348}
  task_28: {agent: agent_1, tick: 226}
  task_29: {agent: agent_0, tick: 379}
  task_30: {agent: agent_0, tick: 174}
  task_31: {agent: agent_3, tick: 75}
  task_32: {agent: agent_9, tick: 148}
  task_33: {agent: agent_3, tick: 295}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 366}
  task_36: {agent: agent_4, tick: 362}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 356}
  task_39: {agent: agent_9, tick: 342}
  task_40: {agent: agent_0, tick: 221}
  task_41: {agent: agent_6, tick: 393}
  task_42: {agent: agent_9, tick: 212}
  task_43: {agent: agent_5, tick: 383}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 157}
  task_46: {agent: agent_8, tick: 73}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_3, tick: 372}
wall_time_s: 0.244490328
