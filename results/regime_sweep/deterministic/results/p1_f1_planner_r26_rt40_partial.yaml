mission: problem_1
approach: planner
seed: 111026
makespan_ticks: 409
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 226, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 301}
  task_1: {agent: agent_5, tick: 105}
  task_2: {agent: agent_2, tick: 38}
  task_3: {agent: agent_1, tick: 217}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_1, tick: 319}
  task_6: {agent: agent_6, tick: 406}
  task_7: {agent: agent_4, tick: 169}
  task_8: {agent: agent_5, tick: 157}
  task_9: {agent: agent_8, tick: 393}
  task_10: {agent: agent_6, tick: 345}
  task_11: {agent: agent_8, tick: 217}
  task_12: {agent: agent_3, tick: 319}
  task_13: {agent: agent_6, tick: 150}
  task_14: {agent: agent_6, tick: 226}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_8, tick: 140}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_8, tick: 353}
  task_19: {agent: agent_7, tick: 405}
  task_20: {agent: agent_9, tick: 408}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_6, tick: 324}
  task_23: {agent: agent_2, tick: 161}
  task_24: {agent: agent_7, tick: 108}
  task_25: {agent: agent_6, tick: 190}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 81}
  task_28: {agent: agent_0, tick: 356}
  task_29: {agent: agent_4, tick: 372}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_8, tick: 198}
  task_32: {agent: agent_9, tick: 313}
  task_33: {agent: agent_5, tick: 399}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_3, tick: 161}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_4, tick: 101}
  task_38: {agent: agent_0, tick: 169}
  task_39: {agent: agent_2, tick: 407}
  task_40: {agent: agent_9, tick: 138}
  task_41: {agent: agent_2, tick: 129}
  task_42: {agent: agent_0, tick: 111}
  task_43: {agent: agent_6, tick: 84}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 171}
  task_46: {agent: agent_7, tick: 282}
  task_47: {agent: agent_2, tick: 316}
  task_48: {agent: agent_1, tick: 139}
  task_49: {agent: agent_8, tick: 288}
wall_time_s: 0.312581359
