mission: problem_1
approach: planner
seed: 113007
makespan_ticks: 681
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 171, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_3, tick: 330, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_2, tick: 434, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 260}
  task_1: {agent: agent_6, tick: 143}
  task_2: {agent: agent_9, tick: 159}
  task_3: {agent: agent_0, tick: 290}
  task_4: {agent: agent_1, tick: 127}
  task_5: {agent: agent_3, tick: 427}
  task_6: {agent: agent_3, tick: 163}
  task_7: {agent: agent_1, tick: 420}
  task_8: {agent: agent_6, tick: 122}
  task_9: {agent: agent_7, tick: 125}
  task_10: {agent: agent_2, tick: 156}
  task_11: {agent: agent_7, tick: 225}
  task_12: {agent: agent_3, tick: 263}
  task_13: {agent: agent_2, tick: 253}
  task_14: {agent: agent_7, tick: 307}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_8, tick: 318}
  task_17: {agent: agent_9, tick: 404}
  task_18: {agent: agent_7, tick: 49}
  task_19: {agent: agent_7, tick: 590}
  task_20: {agent: agent_0, tick: 127}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_2, tick: 315}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_8, tick: 253}
  task_25: {agent: agent_7, tick: 383}
  task_26: {agent: agent_1, tick: 266}
  task_27: {agent: agent_5, tick: 642}
  task_28: {agent: agent_1, tick: 104}
  task_29: {agent: agent_4, tick: 428}
  task_30: {agent: agent_0, tick: 162}
  task_31: {agent: agent_3, tick: 86}
  task_32: {agent: agent_9, tick: 272}
  task_33: {agent: agent_5, tick: 520}
  task_34: {agent: agent_5, tick: 680}
  task_35: {agent: agent_2, tick: 100}
  task_36: {agent: agent_5, tick: 264}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_4, tick: 317}
  task_39: {agent: agent_9, tick: 97}
  task_40: {agent: agent_2, tick: 46}
  task_41: {agent: agent_3, tick: 55}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_8, tick: 150}
  task_44: {agent: agent_7, tick: 92}
  task_45: {agent: agent_6, tick: 291}
  task_46: {agent: agent_6, tick: 38}
  task_47: {agent: agent_0, tick: 330}
  task_48: {agent: agent_4, tick: 168}
  task_49: {agent: agent_7, tick: 164}
wall_time_s: 0.304551067
