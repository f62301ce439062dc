mission: problem_1
approach: planner
seed: 113002
makespan_ticks: 533
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 93, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 320, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 427, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 165}
  task_1: {agent: agent_0, tick: 27}
  task_2: {agent: agent_6, tick: 192}
  task_3: {agent: agent_4, tick: 529}
  task_4: {agent: agent_4, tick: 38}
  task_5: {agent: agent_6, tick: 532}
  task_6: {agent: agent_5, tick: 93}
  task_7: {agent: agent_4, tick: 255}
  task_8: {agent: agent_6, tick: 156}
  task_9: {agent: agent_3, tick: 158}
  task_10: {agent: agent_3, tick: 410}
  task_11: {agent: agent_3, tick: 40}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_2, tick: 239}
  task_14: {agent: agent_7, tick: 467}
  task_15: {agent: agent_7, tick: 242}
  task_16: {agent: agent_3, tick: 312}
  task_17: {agent: agent_9, tick: 488}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_8, tick: 276}
  task_20: {agent: agent_9, tick: 286}
  task_21: {agent: agent_6, tick: 489}
  task_22: {agent: agent_2, tick: 196}
  task_23: {agent: agent_2, tick: 514}
  task_24: {agent: agent_8, tick: 205}
  task_25: {agent: agent_3, tick: 378}
  task_26: {agent: agent_4, tick: 168}
  task_27: {agent: agent_2, tick: 388}
  task_28: {agent: agent_0, tick: 319}
  task_29: {agent: agent_1, tick: 246}
  task_30: {agent: agent_0, tick: 382}
  task_31: {agent: agent_3, tick: 241}
  task_32: {agent: agent_6, tick: 254}
  task_33: {agent: agent_6, tick: 386}
  task_34: {agent: agent_3, tick: 288}
  task_35: {agent: agent_5, tick: 59}
  task_36: {agent: agent_4, tick: 308}
  task_37: {agent: agent_1, tick: 167}
  task_38: {agent: agent_0, tick: 221}
  task_39: {agent: agent_9, tick: 204}
  task_40: {agent: agent_9, tick: 386}
  task_41: {agent: agent_2, tick: 482}
  task_42: {agent: agent_6, tick: 42}
  task_43: {agent: agent_7, tick: 164}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 478}
  task_46: {agent: agent_7, tick: 307}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 90}
  task_49: {agent: agent_3, tick: 197}
wall_time_s: 0.314437508
