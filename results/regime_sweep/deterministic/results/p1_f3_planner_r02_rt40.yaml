mission: problem_1
approach: planner
seed: 113002
makespan_ticks: 593
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 93, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 340, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 467, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 185}
  task_1: {agent: agent_0, tick: 27}
  task_2: {agent: agent_6, tick: 212}
  task_3: {agent: agent_4, tick: 589}
  task_4: {agent: agent_4, tick: 38}
  task_5: {agent: agent_6, tick: 592}
  task_6: {agent: agent_5, tick: 93}
  task_7: {agent: agent_4, tick: 275}
  task_8: {agent: agent_6, tick: 176}
  task_9: {agent: agent_3, tick: 178}
  task_10: {agent: agent_3, tick: 450}
  task_11: {agent: agent_3, tick: 40}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_2, tick: 259}
  task_14: {agent: agent_7, tick: 527}
  task_15: {agent: agent_7, tick: 262}
  task_16: {agent: agent_3, tick: 332}
  task_17: {agent: agent_9, tick: 548}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_8, tick: 296}
  task_20: {agent: agent_9, tick: 306}
  task_21: {agent: agent_6, tick: 549}
  task_22: {agent: agent_2, tick: 216}
  task_23: {agent: agent_2, tick: 574}
  task_24: {agent: agent_8, tick: 225}
  task_25: {agent: agent_3, tick: 418}
  task_26: {agent: agent_4, tick: 188}
  task_27: {agent: agent_2, tick: 428}
  task_28: {agent: agent_0, tick: 339}
  task_29: {agent: agent_1, tick: 266}
  task_30: {agent: agent_0, tick: 422}
  task_31: {agent: agent_3, tick: 261}
  task_32: {agent: agent_6, tick: 274}
  task_33: {agent: agent_6, tick: 426}
  task_34: {agent: agent_3, tick: 308}
  task_35: {agent: agent_5, tick: 59}
  task_36: {agent: agent_4, tick: 328}
  task_37: {agent: agent_1, tick: 187}
  task_38: {agent: agent_0, tick: 241}
  task_39: {agent: agent_9, tick: 224}
  task_40: {agent: agent_9, tick: 426}
  task_41: {agent: agent_2, tick: 542}
  task_42: {agent: agent_6, tick: 42}
  task_43: {agent: agent_7, tick: 184}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 538}
  task_46: {agent: agent_7, tick: 327}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 90}
  task_49: {agent: agent_3, tick: 217}
wall_time_s: 0.318443084
