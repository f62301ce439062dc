mission: problem_1
approach: planner
seed: 112021
makespan_ticks: 543
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 85, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_6, tick: 253, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 461}
  task_1: {agent: agent_4, tick: 478}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_0, tick: 449}
  task_4: {agent: agent_0, tick: 37}
  task_5: {agent: agent_6, tick: 37}
  task_6: {agent: agent_2, tick: 453}
  task_7: {agent: agent_3, tick: 463}
  task_8: {agent: agent_5, tick: 228}
  task_9: {agent: agent_6, tick: 410}
  task_10: {agent: agent_2, tick: 68}
  task_11: {agent: agent_8, tick: 46}
  task_12: {agent: agent_2, tick: 534}
  task_13: {agent: agent_2, tick: 383}
  task_14: {agent: agent_6, tick: 507}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_3, tick: 516}
  task_17: {agent: agent_9, tick: 525}
  task_18: {agent: agent_8, tick: 513}
  task_19: {agent: agent_7, tick: 455}
  task_20: {agent: agent_9, tick: 409}
  task_21: {agent: agent_5, tick: 423}
  task_22: {agent: agent_2, tick: 234}
  task_23: {agent: agent_3, tick: 244}
  task_24: {agent: agent_7, tick: 512}
  task_25: {agent: agent_6, tick: 537}
  task_26: {agent: agent_4, tick: 456}
  task_27: {agent: agent_5, tick: 542}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_4, tick: 538}
  task_30: {agent: agent_0, tick: 60}
  task_31: {agent: agent_3, tick: 216}
  task_32: {agent: agent_0, tick: 232}
  task_33: {agent: agent_6, tick: 220}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 483}
  task_36: {agent: agent_4, tick: 247}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 417}
  task_39: {agent: agent_0, tick: 535}
  task_40: {agent: agent_2, tick: 406}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_9, tick: 219}
  task_43: {agent: agent_8, tick: 438}
  task_44: {agent: agent_7, tick: 230}
  task_45: {agent: agent_5, tick: 58}
  task_46: {agent: agent_6, tick: 73}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_1, tick: 537}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.467608598
