mission: problem_1
approach: adaptive
seed: 112011
makespan_ticks: 485
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 224, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_3, tick: 352, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 121}
  task_1: {agent: agent_6, tick: 137}
  task_2: {agent: agent_6, tick: 183}
  task_3: {agent: agent_4, tick: 284}
  task_4: {agent: agent_1, tick: 282}
  task_5: {agent: agent_4, tick: 141}
  task_6: {agent: agent_2, tick: 43}
  task_7: {agent: agent_1, tick: 142}
  task_8: {agent: agent_5, tick: 143}
  task_9: {agent: agent_3, tick: 143}
  task_10: {agent: agent_2, tick: 295}
  task_11: {agent: agent_5, tick: 452}
  task_12: {agent: agent_5, tick: 240}
  task_13: {agent: agent_1, tick: 195}
  task_14: {agent: agent_8, tick: 143}
  task_15: {agent: agent_7, tick: 97}
  task_16: {agent: agent_8, tick: 60}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_7, tick: 241}
  task_19: {agent: agent_8, tick: 293}
  task_20: {agent: agent_6, tick: 115}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_2, tick: 273}
  task_23: {agent: agent_3, tick: 87}
  task_24: {agent: agent_8, tick: 222}
  task_25: {agent: agent_8, tick: 107}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_2, tick: 134}
  task_28: {agent: agent_3, tick: 201}
  task_29: {agent: agent_4, tick: 76}
  task_30: {agent: agent_6, tick: 167}
  task_31: {agent: agent_5, tick: 484}
  task_32: {agent: agent_9, tick: 238}
  task_33: {agent: agent_3, tick: 288}
  task_34: {agent: agent_2, tick: 171}
  task_35: {agent: agent_5, tick: 274}
  task_36: {agent: agent_1, tick: 239}
  task_37: {agent: agent_1, tick: 75}
  task_38: {agent: agent_4, tick: 197}
  task_39: {agent: agent_0, tick: 175}
  task_40: {agent: agent_9, tick: 138}
  task_41: {agent: agent_3, tick: 55}
  task_42: {agent: agent_6, tick: 42}
  task_43: {agent: agent_7, tick: 167}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 189}
  task_46: {agent: agent_7, tick: 285}
  task_47: {agent: agent_9, tick: 294}
  task_48: {agent: agent_0, tick: 271}
  task_49: {agent: agent_5, tick: 429}
wall_time_s: 0.254566459
