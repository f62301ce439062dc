mission: problem_1
approach: planner
seed: 113029
makespan_ticks: 524
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 183, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 236, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_2, tick: 390, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_3, tick: 291}
  task_1: {agent: agent_6, tick: 322}
  task_2: {agent: agent_9, tick: 32}
  task_3: {agent: agent_1, tick: 300}
  task_4: {agent: agent_4, tick: 276}
  task_5: {agent: agent_0, tick: 490}
  task_6: {agent: agent_3, tick: 523}
  task_7: {agent: agent_1, tick: 160}
  task_8: {agent: agent_3, tick: 350}
  task_9: {agent: agent_7, tick: 59}
  task_10: {agent: agent_3, tick: 91}
  task_11: {agent: agent_8, tick: 367}
  task_12: {agent: agent_3, tick: 222}
  task_13: {agent: agent_4, tick: 116}
  task_14: {agent: agent_8, tick: 132}
  task_15: {agent: agent_7, tick: 140}
  task_16: {agent: agent_8, tick: 81}
  task_17: {agent: agent_2, tick: 148}
  task_18: {agent: agent_5, tick: 153}
  task_19: {agent: agent_6, tick: 445}
  task_20: {agent: agent_0, tick: 159}
  task_21: {agent: agent_3, tick: 437}
  task_22: {agent: agent_6, tick: 125}
  task_23: {agent: agent_2, tick: 110}
  task_24: {agent: agent_8, tick: 296}
  task_25: {agent: agent_3, tick: 60}
  task_26: {agent: agent_0, tick: 86}
  task_27: {agent: agent_2, tick: 325}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_5, tick: 120}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_6, tick: 236}
  task_32: {agent: agent_9, tick: 169}
  task_33: {agent: agent_5, tick: 87}
  task_34: {agent: agent_2, tick: 362}
  task_35: {agent: agent_3, tick: 152}
  task_36: {agent: agent_4, tick: 160}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 470}
  task_39: {agent: agent_9, tick: 317}
  task_40: {agent: agent_2, tick: 46}
  task_41: {agent: agent_2, tick: 276}
  task_42: {agent: agent_9, tick: 93}
  task_43: {agent: agent_8, tick: 490}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 318}
  task_46: {agent: agent_5, tick: 39}
  task_47: {agent: agent_0, tick: 446}
  task_48: {agent: agent_0, tick: 336}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.489089947
