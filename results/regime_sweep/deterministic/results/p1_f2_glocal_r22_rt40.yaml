mission: problem_1
approach: glocal
seed: 112022
makespan_ticks: 423
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 116, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_2, tick: 254, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 234}
  task_1: {agent: agent_6, tick: 284}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_6, tick: 162}
  task_4: {agent: agent_5, tick: 159}
  task_5: {agent: agent_4, tick: 270}
  task_6: {agent: agent_2, tick: 43}
  task_7: {agent: agent_1, tick: 150}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_7, tick: 229}
  task_10: {agent: agent_2, tick: 92}
  task_11: {agent: agent_7, tick: 290}
  task_12: {agent: agent_3, tick: 293}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_8, tick: 245}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_8, tick: 284}
  task_17: {agent: agent_0, tick: 216}
  task_18: {agent: agent_5, tick: 221}
  task_19: {agent: agent_6, tick: 422}
  task_20: {agent: agent_0, tick: 100}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_2, tick: 152}
  task_23: {agent: agent_0, tick: 232}
  task_24: {agent: agent_3, tick: 243}
  task_25: {agent: agent_8, tick: 209}
  task_26: {agent: agent_5, tick: 129}
  task_27: {agent: agent_2, tick: 250}
  task_28: {agent: agent_4, tick: 128}
  task_29: {agent: agent_5, tick: 242}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_3, tick: 86}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 290}
  task_34: {agent: agent_3, tick: 395}
  task_35: {agent: agent_3, tick: 205}
  task_36: {agent: agent_3, tick: 150}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 291}
  task_39: {agent: agent_6, tick: 347}
  task_40: {agent: agent_0, tick: 289}
  task_41: {agent: agent_3, tick: 55}
  task_42: {agent: agent_6, tick: 262}
  task_43: {agent: agent_7, tick: 169}
  task_44: {agent: agent_8, tick: 113}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_6, tick: 84}
  task_47: {agent: agent_6, tick: 201}
  task_48: {agent: agent_4, tick: 231}
  task_49: {agent: agent_7, tick: 268}
wall_time_s: 0.092503061
