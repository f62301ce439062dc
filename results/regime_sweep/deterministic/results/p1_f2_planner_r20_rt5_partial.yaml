mission: problem_1
approach: planner
seed: 112020
makespan_ticks: 368
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 85, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_3, tick: 254, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 294}
  task_1: {agent: agent_1, tick: 197}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_5, tick: 235}
  task_4: {agent: agent_4, tick: 120}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_4, tick: 309}
  task_8: {agent: agent_2, tick: 166}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_2, tick: 341}
  task_11: {agent: agent_5, tick: 325}
  task_12: {agent: agent_2, tick: 214}
  task_13: {agent: agent_4, tick: 197}
  task_14: {agent: agent_7, tick: 201}
  task_15: {agent: agent_3, tick: 165}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_9, tick: 308}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_7, tick: 367}
  task_20: {agent: agent_0, tick: 186}
  task_21: {agent: agent_6, tick: 249}
  task_22: {agent: agent_2, tick: 319}
  task_23: {agent: agent_5, tick: 351}
  task_24: {agent: agent_7, tick: 295}
  task_25: {agent: agent_7, tick: 164}
  task_26: {agent: agent_1, tick: 314}
  task_27: {agent: agent_3, tick: 247}
  task_28: {agent: agent_3, tick: 360}
  task_29: {agent: agent_5, tick: 154}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_8, tick: 345}
  task_32: {agent: agent_0, tick: 84}
  task_33: {agent: agent_6, tick: 298}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 364}
  task_38: {agent: agent_0, tick: 351}
  task_39: {agent: agent_9, tick: 144}
  task_40: {agent: agent_9, tick: 222}
  task_41: {agent: agent_3, tick: 294}
  task_42: {agent: agent_0, tick: 236}
  task_43: {agent: agent_6, tick: 159}
  task_44: {agent: agent_8, tick: 280}
  task_45: {agent: agent_8, tick: 186}
  task_46: {agent: agent_8, tick: 108}
  task_47: {agent: agent_6, tick: 336}
  task_48: {agent: agent_1, tick: 177}
  task_49: {agent: agent_5, tick: 303}
wall_time_s: 0.68197021
