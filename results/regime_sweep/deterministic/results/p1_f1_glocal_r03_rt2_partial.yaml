mission: problem_1
approach: glocal
seed: 111003
makespan_ticks: 413
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 241, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 127}
  task_1: {agent: agent_0, tick: 60}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_4, tick: 121}
  task_4: {agent: agent_0, tick: 153}
  task_5: {agent: agent_4, tick: 166}
  task_6: {agent: agent_3, tick: 241}
  task_7: {agent: agent_2, tick: 210}
  task_8: {agent: agent_2, tick: 125}
  task_9: {agent: agent_6, tick: 188}
  task_10: {agent: agent_3, tick: 291}
  task_11: {agent: agent_6, tick: 137}
  task_12: {agent: agent_5, tick: 316}
  task_13: {agent: agent_1, tick: 305}
  task_14: {agent: agent_8, tick: 283}
  task_15: {agent: agent_8, tick: 104}
  task_16: {agent: agent_8, tick: 233}
  task_17: {agent: agent_9, tick: 253}
  task_18: {agent: agent_6, tick: 285}
  task_19: {agent: agent_7, tick: 240}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_3, tick: 189}
  task_23: {agent: agent_5, tick: 146}
  task_24: {agent: agent_7, tick: 297}
  task_25: {agent: agent_8, tick: 313}
  task_26: {agent: agent_0, tick: 123}
  task_27: {agent: agent_3, tick: 81}
  task_28: {agent: agent_1, tick: 226}
  task_29: {agent: agent_6, tick: 224}
  task_30: {agent: agent_9, tick: 104}
  task_31: {agent: agent_5, tick: 184}
  task_32: {agent: agent_9, tick: 171}
  task_33: {agent: agent_5, tick: 412}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 265}
  task_36: {agent: agent_2, tick: 311}
  task_37: {agent: agent_2, tick: 265}
  task_38: {agent: agent_4, tick: 222}
  task_39: {agent: agent_0, tick: 243}
  task_40: {agent: agent_2, tick: 282}
  task_41: {agent: agent_6, tick: 110}
  task_42: {agent: agent_0, tick: 316}
  task_43: {agent: agent_8, tick: 174}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 161}
  task_46: {agent: agent_7, tick: 83}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 295}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.089147162
