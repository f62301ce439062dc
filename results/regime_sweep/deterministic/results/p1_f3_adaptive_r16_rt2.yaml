mission: problem_1
approach: adaptive
seed: 113016
makespan_ticks: 457
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 141, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_4, tick: 262, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_1, tick: 349, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 307}
  task_1: {agent: agent_0, tick: 85}
  task_2: {agent: agent_9, tick: 32}
  task_3: {agent: agent_4, tick: 250}
  task_4: {agent: agent_1, tick: 141}
  task_5: {agent: agent_0, tick: 456}
  task_6: {agent: agent_2, tick: 67}
  task_7: {agent: agent_1, tick: 104}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 264}
  task_10: {agent: agent_3, tick: 78}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_6, tick: 69}
  task_13: {agent: agent_3, tick: 131}
  task_14: {agent: agent_5, tick: 346}
  task_15: {agent: agent_8, tick: 139}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_0, tick: 315}
  task_18: {agent: agent_6, tick: 347}
  task_19: {agent: agent_6, tick: 138}
  task_20: {agent: agent_9, tick: 118}
  task_21: {agent: agent_5, tick: 141}
  task_22: {agent: agent_5, tick: 316}
  task_23: {agent: agent_0, tick: 331}
  task_24: {agent: agent_7, tick: 215}
  task_25: {agent: agent_7, tick: 286}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_2, tick: 252}
  task_28: {agent: agent_0, tick: 254}
  task_29: {agent: agent_4, tick: 76}
  task_30: {agent: agent_6, tick: 192}
  task_31: {agent: agent_8, tick: 204}
  task_32: {agent: agent_9, tick: 204}
  task_33: {agent: agent_6, tick: 303}
  task_34: {agent: agent_2, tick: 289}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_2, tick: 126}
  task_37: {agent: agent_1, tick: 208}
  task_38: {agent: agent_6, tick: 442}
  task_39: {agent: agent_9, tick: 336}
  task_40: {agent: agent_2, tick: 98}
  task_41: {agent: agent_2, tick: 204}
  task_42: {agent: agent_9, tick: 268}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_5, tick: 197}
  task_45: {agent: agent_7, tick: 147}
  task_46: {agent: agent_8, tick: 324}
  task_47: {agent: agent_6, tick: 258}
  task_48: {agent: agent_4, tick: 172}
  task_49: {agent: agent_8, tick: 58}
wall_time_s: 0.223298817
