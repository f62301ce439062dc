mission: problem_1
approach: adaptive
seed: 112011
makespan_ticks: 447
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 224, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_2, tick: 285, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 121}
  task_1: {agent: agent_6, tick: 137}
  task_2: {agent: agent_6, tick: 183}
  task_3: {agent: agent_1, tick: 395}
  task_4: {agent: agent_2, tick: 357}
  task_5: {agent: agent_4, tick: 141}
  task_6: {agent: agent_2, tick: 43}
  task_7: {agent: agent_1, tick: 142}
  task_8: {agent: agent_5, tick: 143}
  task_9: {agent: agent_3, tick: 143}
  task_10: {agent: agent_2, tick: 255}
  task_11: {agent: agent_8, tick: 316}
  task_12: {agent: agent_6, tick: 446}
  task_13: {agent: agent_1, tick: 195}
  task_14: {agent: agent_8, tick: 143}
  task_15: {agent: agent_7, tick: 97}
  task_16: {agent: agent_8, tick: 60}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_7, tick: 339}
  task_19: {agent: agent_5, tick: 345}
  task_20: {agent: agent_6, tick: 115}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_3, tick: 399}
  task_23: {agent: agent_3, tick: 87}
  task_24: {agent: agent_8, tick: 222}
  task_25: {agent: agent_8, tick: 107}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_2, tick: 134}
  task_28: {agent: agent_3, tick: 201}
  task_29: {agent: agent_4, tick: 76}
  task_30: {agent: agent_6, tick: 167}
  task_31: {agent: agent_8, tick: 348}
  task_32: {agent: agent_9, tick: 281}
  task_33: {agent: agent_6, tick: 346}
  task_34: {agent: agent_2, tick: 171}
  task_35: {agent: agent_3, tick: 312}
  task_36: {agent: agent_1, tick: 260}
  task_37: {agent: agent_1, tick: 75}
  task_38: {agent: agent_4, tick: 197}
  task_39: {agent: agent_0, tick: 175}
  task_40: {agent: agent_9, tick: 138}
  task_41: {agent: agent_3, tick: 55}
  task_42: {agent: agent_6, tick: 42}
  task_43: {agent: agent_7, tick: 167}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 189}
  task_46: {agent: agent_7, tick: 277}
  task_47: {agent: agent_2, tick: 427}
  task_48: {agent: agent_0, tick: 351}
  task_49: {agent: agent_6, tick: 254}
wall_time_s: 0.629461679
