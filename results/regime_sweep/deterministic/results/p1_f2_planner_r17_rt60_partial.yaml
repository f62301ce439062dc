mission: problem_1
approach: planner
seed: 112017
makespan_ticks: 499
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 81, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 193, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 192}
  task_1: {agent: agent_2, tick: 175}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_5, tick: 385}
  task_4: {agent: agent_5, tick: 294}
  task_5: {agent: agent_0, tick: 403}
  task_6: {agent: agent_6, tick: 307}
  task_7: {agent: agent_1, tick: 404}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 374}
  task_10: {agent: agent_3, tick: 445}
  task_11: {agent: agent_8, tick: 480}
  task_12: {agent: agent_5, tick: 188}
  task_13: {agent: agent_4, tick: 354}
  task_14: {agent: agent_3, tick: 365}
  task_15: {agent: agent_8, tick: 332}
  task_16: {agent: agent_6, tick: 174}
  task_17: {agent: agent_9, tick: 368}
  task_18: {agent: agent_8, tick: 421}
  task_19: {agent: agent_7, tick: 437}
  task_20: {agent: agent_2, tick: 475}
  task_21: {agent: agent_6, tick: 413}
  task_22: {agent: agent_3, tick: 423}
  task_23: {agent: agent_5, tick: 487}
  task_24: {agent: agent_7, tick: 366}
  task_25: {agent: agent_3, tick: 479}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 292}
  task_28: {agent: agent_4, tick: 438}
  task_29: {agent: agent_5, tick: 422}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_3, tick: 172}
  task_32: {agent: agent_9, tick: 464}
  task_33: {agent: agent_6, tick: 486}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_4, tick: 306}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 300}
  task_39: {agent: agent_2, tick: 393}
  task_40: {agent: agent_0, tick: 485}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_0, tick: 371}
  task_43: {agent: agent_8, tick: 192}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 498}
  task_46: {agent: agent_6, tick: 437}
  task_47: {agent: agent_0, tick: 310}
  task_48: {agent: agent_2, tick: 324}
  task_49: {agent: agent_7, tick: 273}
wall_time_s: 0.858140597
