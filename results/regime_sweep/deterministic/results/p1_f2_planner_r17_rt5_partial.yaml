mission: problem_1
approach: planner
seed: 112017
makespan_ticks: 389
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 81, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 138, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 137}
  task_1: {agent: agent_2, tick: 120}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_5, tick: 275}
  task_4: {agent: agent_5, tick: 184}
  task_5: {agent: agent_0, tick: 293}
  task_6: {agent: agent_6, tick: 197}
  task_7: {agent: agent_1, tick: 294}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 264}
  task_10: {agent: agent_3, tick: 335}
  task_11: {agent: agent_8, tick: 370}
  task_12: {agent: agent_5, tick: 133}
  task_13: {agent: agent_4, tick: 244}
  task_14: {agent: agent_3, tick: 255}
  task_15: {agent: agent_8, tick: 222}
  task_16: {agent: agent_6, tick: 119}
  task_17: {agent: agent_9, tick: 258}
  task_18: {agent: agent_8, tick: 311}
  task_19: {agent: agent_7, tick: 327}
  task_20: {agent: agent_2, tick: 365}
  task_21: {agent: agent_6, tick: 303}
  task_22: {agent: agent_3, tick: 313}
  task_23: {agent: agent_5, tick: 377}
  task_24: {agent: agent_7, tick: 256}
  task_25: {agent: agent_3, tick: 369}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 182}
  task_28: {agent: agent_4, tick: 328}
  task_29: {agent: agent_5, tick: 312}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_3, tick: 117}
  task_32: {agent: agent_9, tick: 354}
  task_33: {agent: agent_6, tick: 376}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_4, tick: 196}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 190}
  task_39: {agent: agent_2, tick: 283}
  task_40: {agent: agent_0, tick: 375}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_0, tick: 261}
  task_43: {agent: agent_8, tick: 137}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 388}
  task_46: {agent: agent_6, tick: 327}
  task_47: {agent: agent_0, tick: 200}
  task_48: {agent: agent_2, tick: 214}
  task_49: {agent: agent_7, tick: 163}
wall_time_s: 0.308549308
