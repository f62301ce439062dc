mission: problem_1
approach: planner
seed: 113008
makespan_ticks: 571
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 183, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_6, tick: 339, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_2, tick: 420, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 277}
  task_1: {agent: agent_1, tick: 137}
  task_2: {agent: agent_6, tick: 244}
  task_3: {agent: agent_4, tick: 310}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_0, tick: 316}
  task_6: {agent: agent_5, tick: 123}
  task_7: {agent: agent_2, tick: 95}
  task_8: {agent: agent_2, tick: 278}
  task_9: {agent: agent_3, tick: 123}
  task_10: {agent: agent_5, tick: 173}
  task_11: {agent: agent_6, tick: 294}
  task_12: {agent: agent_5, tick: 513}
  task_13: {agent: agent_1, tick: 410}
  task_14: {agent: agent_8, tick: 322}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_7, tick: 138}
  task_17: {agent: agent_9, tick: 413}
  task_18: {agent: agent_7, tick: 320}
  task_19: {agent: agent_8, tick: 562}
  task_20: {agent: agent_9, tick: 100}
  task_21: {agent: agent_3, tick: 318}
  task_22: {agent: agent_5, tick: 272}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_8, tick: 259}
  task_25: {agent: agent_7, tick: 96}
  task_26: {agent: agent_1, tick: 285}
  task_27: {agent: agent_3, tick: 570}
  task_28: {agent: agent_4, tick: 166}
  task_29: {agent: agent_1, tick: 559}
  task_30: {agent: agent_2, tick: 310}
  task_31: {agent: agent_6, tick: 326}
  task_32: {agent: agent_9, tick: 284}
  task_33: {agent: agent_3, tick: 409}
  task_34: {agent: agent_6, tick: 120}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_4, tick: 101}
  task_38: {agent: agent_0, tick: 113}
  task_39: {agent: agent_0, tick: 176}
  task_40: {agent: agent_6, tick: 68}
  task_41: {agent: agent_3, tick: 55}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_8, tick: 150}
  task_44: {agent: agent_3, tick: 157}
  task_45: {agent: agent_5, tick: 58}
  task_46: {agent: agent_6, tick: 521}
  task_47: {agent: agent_9, tick: 163}
  task_48: {agent: agent_4, tick: 516}
  task_49: {agent: agent_7, tick: 256}
wall_time_s: 0.338592417
