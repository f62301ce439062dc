mission: problem_1
approach: planner
seed: 112017
makespan_ticks: 459
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 81, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 173, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 172}
  task_1: {agent: agent_2, tick: 155}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_5, tick: 345}
  task_4: {agent: agent_5, tick: 254}
  task_5: {agent: agent_0, tick: 363}
  task_6: {agent: agent_6, tick: 267}
  task_7: {agent: agent_1, tick: 364}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 334}
  task_10: {agent: agent_3, tick: 405}
  task_11: {agent: agent_8, tick: 440}
  task_12: {agent: agent_5, tick: 168}
  task_13: {agent: agent_4, tick: 314}
  task_14: {agent: agent_3, tick: 325}
  task_15: {agent: agent_8, tick: 292}
  task_16: {agent: agent_6, tick: 154}
  task_17: {agent: agent_9, tick: 328}
  task_18: {agent: agent_8, tick: 381}
  task_19: {agent: agent_7, tick: 397}
  task_20: {agent: agent_2, tick: 435}
  task_21: {agent: agent_6, tick: 373}
  task_22: {agent: agent_3, tick: 383}
  task_23: {agent: agent_5, tick: 447}
  task_24: {agent: agent_7, tick: 326}
  task_25: {agent: agent_3, tick: 439}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 252}
  task_28: {agent: agent_4, tick: 398}
  task_29: {agent: agent_5, tick: 382}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_3, tick: 152}
  task_32: {agent: agent_9, tick: 424}
  task_33: {agent: agent_6, tick: 446}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_4, tick: 266}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 260}
  task_39: {agent: agent_2, tick: 353}
  task_40: {agent: agent_0, tick: 445}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_0, tick: 331}
  task_43: {agent: agent_8, tick: 172}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 458}
  task_46: {agent: agent_6, tick: 397}
  task_47: {agent: agent_0, tick: 270}
  task_48: {agent: agent_2, tick: 284}
  task_49: {agent: agent_7, tick: 233}
wall_time_s: 0.279299365
