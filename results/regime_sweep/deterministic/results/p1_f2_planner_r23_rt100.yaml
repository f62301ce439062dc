mission: problem_1
approach: planner
seed: 112023
makespan_ticks: 548
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 160, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 368, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 332}
  task_1: {agent: agent_5, tick: 24}
  task_2: {agent: agent_9, tick: 539}
  task_3: {agent: agent_6, tick: 159}
  task_4: {agent: agent_5, tick: 61}
  task_5: {agent: agent_4, tick: 545}
  task_6: {agent: agent_2, tick: 305}
  task_7: {agent: agent_1, tick: 150}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_7, tick: 488}
  task_10: {agent: agent_3, tick: 347}
  task_11: {agent: agent_5, tick: 139}
  task_12: {agent: agent_2, tick: 107}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_3, tick: 547}
  task_15: {agent: agent_6, tick: 347}
  task_16: {agent: agent_3, tick: 268}
  task_17: {agent: agent_0, tick: 294}
  task_18: {agent: agent_7, tick: 535}
  task_19: {agent: agent_7, tick: 110}
  task_20: {agent: agent_9, tick: 148}
  task_21: {agent: agent_6, tick: 89}
  task_22: {agent: agent_3, tick: 517}
  task_23: {agent: agent_0, tick: 311}
  task_24: {agent: agent_7, tick: 296}
  task_25: {agent: agent_3, tick: 316}
  task_26: {agent: agent_4, tick: 161}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_0, tick: 134}
  task_29: {agent: agent_6, tick: 542}
  task_30: {agent: agent_2, tick: 342}
  task_31: {agent: agent_5, tick: 297}
  task_32: {agent: agent_0, tick: 72}
  task_33: {agent: agent_2, tick: 518}
  task_34: {agent: agent_3, tick: 139}
  task_35: {agent: agent_2, tick: 141}
  task_36: {agent: agent_0, tick: 494}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_4, tick: 515}
  task_39: {agent: agent_9, tick: 301}
  task_40: {agent: agent_0, tick: 367}
  task_41: {agent: agent_3, tick: 97}
  task_42: {agent: agent_9, tick: 502}
  task_43: {agent: agent_8, tick: 112}
  task_44: {agent: agent_5, tick: 96}
  task_45: {agent: agent_5, tick: 512}
  task_46: {agent: agent_6, tick: 38}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 322}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.27601508
