mission: problem_1
approach: planner
seed: 112021
makespan_ticks: 363
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 85, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_6, tick: 163, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 281}
  task_1: {agent: agent_4, tick: 298}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_0, tick: 269}
  task_4: {agent: agent_0, tick: 37}
  task_5: {agent: agent_6, tick: 37}
  task_6: {agent: agent_2, tick: 273}
  task_7: {agent: agent_3, tick: 283}
  task_8: {agent: agent_5, tick: 138}
  task_9: {agent: agent_6, tick: 230}
  task_10: {agent: agent_2, tick: 68}
  task_11: {agent: agent_8, tick: 46}
  task_12: {agent: agent_2, tick: 354}
  task_13: {agent: agent_2, tick: 203}
  task_14: {agent: agent_6, tick: 327}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_3, tick: 336}
  task_17: {agent: agent_9, tick: 345}
  task_18: {agent: agent_8, tick: 333}
  task_19: {agent: agent_7, tick: 275}
  task_20: {agent: agent_9, tick: 229}
  task_21: {agent: agent_5, tick: 243}
  task_22: {agent: agent_2, tick: 144}
  task_23: {agent: agent_3, tick: 154}
  task_24: {agent: agent_7, tick: 332}
  task_25: {agent: agent_6, tick: 357}
  task_26: {agent: agent_4, tick: 276}
  task_27: {agent: agent_5, tick: 362}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_4, tick: 358}
  task_30: {agent: agent_0, tick: 60}
  task_31: {agent: agent_3, tick: 126}
  task_32: {agent: agent_0, tick: 142}
  task_33: {agent: agent_6, tick: 130}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 303}
  task_36: {agent: agent_4, tick: 157}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 237}
  task_39: {agent: agent_0, tick: 355}
  task_40: {agent: agent_2, tick: 226}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_9, tick: 129}
  task_43: {agent: agent_8, tick: 258}
  task_44: {agent: agent_7, tick: 140}
  task_45: {agent: agent_5, tick: 58}
  task_46: {agent: agent_6, tick: 73}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_1, tick: 357}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.405400904
