mission: problem_1
approach: planner
seed: 113007
makespan_ticks: 484
tick_s: 1.0
failures:
  - {agent: agent_7, tick: 171, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_3, tick: 293, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 347, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 230}
  task_1: {agent: agent_6, tick: 143}
  task_2: {agent: agent_9, tick: 159}
  task_3: {agent: agent_1, tick: 262}
  task_4: {agent: agent_1, tick: 127}
  task_5: {agent: agent_0, tick: 292}
  task_6: {agent: agent_3, tick: 163}
  task_7: {agent: agent_1, tick: 407}
  task_8: {agent: agent_6, tick: 122}
  task_9: {agent: agent_7, tick: 125}
  task_10: {agent: agent_2, tick: 156}
  task_11: {agent: agent_5, tick: 346}
  task_12: {agent: agent_6, tick: 472}
  task_13: {agent: agent_2, tick: 273}
  task_14: {agent: agent_8, tick: 247}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_5, tick: 260}
  task_17: {agent: agent_9, tick: 439}
  task_18: {agent: agent_7, tick: 49}
  task_19: {agent: agent_3, tick: 292}
  task_20: {agent: agent_0, tick: 127}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_2, tick: 230}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_3, tick: 221}
  task_25: {agent: agent_8, tick: 276}
  task_26: {agent: agent_0, tick: 412}
  task_27: {agent: agent_5, tick: 464}
  task_28: {agent: agent_1, tick: 104}
  task_29: {agent: agent_0, tick: 227}
  task_30: {agent: agent_0, tick: 162}
  task_31: {agent: agent_3, tick: 86}
  task_32: {agent: agent_0, tick: 483}
  task_33: {agent: agent_6, tick: 231}
  task_34: {agent: agent_5, tick: 409}
  task_35: {agent: agent_2, tick: 100}
  task_36: {agent: agent_5, tick: 234}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_4, tick: 411}
  task_39: {agent: agent_9, tick: 97}
  task_40: {agent: agent_2, tick: 46}
  task_41: {agent: agent_3, tick: 55}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_8, tick: 150}
  task_44: {agent: agent_7, tick: 92}
  task_45: {agent: agent_8, tick: 430}
  task_46: {agent: agent_6, tick: 38}
  task_47: {agent: agent_9, tick: 244}
  task_48: {agent: agent_4, tick: 168}
  task_49: {agent: agent_7, tick: 164}
wall_time_s: 0.305494264
