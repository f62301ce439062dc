mission: problem_1
approach: glocal
seed: 112003
makespan_ticks: 359
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 87, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_6, tick: 245, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 215}
  task_1: {agent: agent_5, tick: 24}
  task_2: {agent: agent_2, tick: 38}
  task_3: {agent: agent_2, tick: 261}
  task_4: {agent: agent_1, tick: 284}
  task_5: {agent: agent_2, tick: 97}
  task_6: {agent: agent_5, tick: 278}
  task_7: {agent: agent_1, tick: 247}
  task_8: {agent: agent_5, tick: 75}
  task_9: {agent: agent_8, tick: 232}
  task_10: {agent: agent_3, tick: 104}
  task_11: {agent: agent_3, tick: 282}
  task_12: {agent: agent_5, tick: 172}
  task_13: {agent: agent_3, tick: 70}
  task_14: {agent: agent_3, tick: 193}
  task_15: {agent: agent_8, tick: 190}
  task_16: {agent: agent_3, tick: 232}
  task_17: {agent: agent_9, tick: 358}
  task_18: {agent: agent_8, tick: 279}
  task_19: {agent: agent_7, tick: 205}
  task_20: {agent: agent_0, tick: 282}
  task_21: {agent: agent_2, tick: 191}
  task_22: {agent: agent_3, tick: 163}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_5, tick: 224}
  task_25: {agent: agent_7, tick: 284}
  task_26: {agent: agent_0, tick: 353}
  task_27: {agent: agent_6, tick: 139}
  task_28: {agent: agent_3, tick: 333}
  task_29: {agent: agent_2, tick: 346}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_6, tick: 89}
  task_32: {agent: agent_9, tick: 275}
  task_33: {agent: agent_2, tick: 313}
  task_34: {agent: agent_6, tick: 176}
  task_35: {agent: agent_5, tick: 243}
  task_36: {agent: agent_1, tick: 170}
  task_37: {agent: agent_1, tick: 130}
  task_38: {agent: agent_0, tick: 170}
  task_39: {agent: agent_9, tick: 97}
  task_40: {agent: agent_9, tick: 175}
  task_41: {agent: agent_6, tick: 232}
  task_42: {agent: agent_0, tick: 112}
  task_43: {agent: agent_8, tick: 112}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 122}
  task_46: {agent: agent_7, tick: 83}
  task_47: {agent: agent_2, tick: 141}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.198802087
