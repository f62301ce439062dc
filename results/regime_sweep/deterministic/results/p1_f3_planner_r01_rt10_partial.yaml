mission: problem_1
approach: planner
seed: 113001
makespan_ticks: 425
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 137, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_3, tick: 301, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 332, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 399}
  task_1: {agent: agent_5, tick: 82}
  task_2: {agent: agent_9, tick: 32}
  task_3: {agent: agent_1, tick: 206}
  task_4: {agent: agent_6, tick: 35}
  task_5: {agent: agent_4, tick: 288}
  task_6: {agent: agent_2, tick: 195}
  task_7: {agent: agent_4, tick: 127}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_7, tick: 362}
  task_10: {agent: agent_2, tick: 120}
  task_11: {agent: agent_8, tick: 289}
  task_12: {agent: agent_3, tick: 376}
  task_13: {agent: agent_5, tick: 284}
  task_14: {agent: agent_7, tick: 183}
  task_15: {agent: agent_6, tick: 97}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_9, tick: 376}
  task_18: {agent: agent_7, tick: 301}
  task_19: {agent: agent_8, tick: 197}
  task_20: {agent: agent_0, tick: 281}
  task_21: {agent: agent_6, tick: 192}
  task_22: {agent: agent_2, tick: 98}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_8, tick: 424}
  task_25: {agent: agent_5, tick: 331}
  task_26: {agent: agent_4, tick: 419}
  task_27: {agent: agent_3, tick: 220}
  task_28: {agent: agent_0, tick: 73}
  task_29: {agent: agent_1, tick: 111}
  task_30: {agent: agent_9, tick: 216}
  task_31: {agent: agent_3, tick: 169}
  task_32: {agent: agent_9, tick: 93}
  task_33: {agent: agent_2, tick: 372}
  task_34: {agent: agent_3, tick: 58}
  task_35: {agent: agent_3, tick: 300}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_5, tick: 232}
  task_38: {agent: agent_4, tick: 259}
  task_39: {agent: agent_6, tick: 406}
  task_40: {agent: agent_0, tick: 164}
  task_41: {agent: agent_3, tick: 114}
  task_42: {agent: agent_9, tick: 181}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_7, tick: 396}
  task_45: {agent: agent_6, tick: 295}
  task_46: {agent: agent_6, tick: 217}
  task_47: {agent: agent_2, tick: 287}
  task_48: {agent: agent_1, tick: 282}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.343984943
