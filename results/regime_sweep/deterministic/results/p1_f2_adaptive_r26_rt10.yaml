mission: problem_1
approach: adaptive
seed: 112026
makespan_ticks: 435
tick_s: 1.0
failures:
  - {agent: agent_1, tick: 85, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 254, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 85}
  task_1: {agent: agent_4, tick: 337}
  task_2: {agent: agent_2, tick: 60}
  task_3: {agent: agent_0, tick: 172}
  task_4: {agent: agent_2, tick: 41}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_3, tick: 355}
  task_7: {agent: agent_0, tick: 428}
  task_8: {agent: agent_3, tick: 173}
  task_9: {agent: agent_8, tick: 151}
  task_10: {agent: agent_2, tick: 149}
  task_11: {agent: agent_8, tick: 315}
  task_12: {agent: agent_2, tick: 333}
  task_13: {agent: agent_4, tick: 219}
  task_14: {agent: agent_7, tick: 133}
  task_15: {agent: agent_8, tick: 232}
  task_16: {agent: agent_7, tick: 71}
  task_17: {agent: agent_9, tick: 361}
  task_18: {agent: agent_8, tick: 392}
  task_19: {agent: agent_7, tick: 335}
  task_20: {agent: agent_9, tick: 192}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_2, tick: 209}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_3, tick: 320}
  task_25: {agent: agent_7, tick: 414}
  task_26: {agent: agent_2, tick: 413}
  task_27: {agent: agent_5, tick: 303}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_5, tick: 386}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_8, tick: 47}
  task_32: {agent: agent_0, tick: 72}
  task_33: {agent: agent_5, tick: 434}
  task_34: {agent: agent_3, tick: 431}
  task_35: {agent: agent_3, tick: 281}
  task_36: {agent: agent_0, tick: 351}
  task_37: {agent: agent_4, tick: 167}
  task_38: {agent: agent_6, tick: 171}
  task_39: {agent: agent_6, tick: 234}
  task_40: {agent: agent_9, tick: 65}
  task_41: {agent: agent_5, tick: 221}
  task_42: {agent: agent_9, tick: 243}
  task_43: {agent: agent_7, tick: 231}
  task_44: {agent: agent_8, tick: 118}
  task_45: {agent: agent_3, tick: 220}
  task_46: {agent: agent_6, tick: 84}
  task_47: {agent: agent_0, tick: 211}
  task_48: {agent: agent_4, tick: 400}
  task_49: {agent: agent_8, tick: 292}
wall_time_s: 0.282616897
