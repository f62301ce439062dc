mission: problem_1
approach: planner
seed: 111012
makespan_ticks: 391
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 111, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 215}
  task_1: {agent: agent_1, tick: 271}
  task_2: {agent: agent_9, tick: 32}
  task_3: {agent: agent_4, tick: 309}
  task_4: {agent: agent_0, tick: 26}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_2, tick: 94}
  task_7: {agent: agent_1, tick: 361}
  task_8: {agent: agent_2, tick: 311}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_5, tick: 390}
  task_11: {agent: agent_3, tick: 237}
  task_12: {agent: agent_3, tick: 109}
  task_13: {agent: agent_2, tick: 211}
  task_14: {agent: agent_8, tick: 254}
  task_15: {agent: agent_7, tick: 200}
  task_16: {agent: agent_3, tick: 330}
  task_17: {agent: agent_9, tick: 380}
  task_18: {agent: agent_7, tick: 83}
  task_19: {agent: agent_8, tick: 181}
  task_20: {agent: agent_9, tick: 212}
  task_21: {agent: agent_5, tick: 226}
  task_22: {agent: agent_5, tick: 368}
  task_23: {agent: agent_0, tick: 82}
  task_24: {agent: agent_8, tick: 377}
  task_25: {agent: agent_8, tick: 284}
  task_26: {agent: agent_4, tick: 386}
  task_27: {agent: agent_3, tick: 296}
  task_28: {agent: agent_1, tick: 209}
  task_29: {agent: agent_6, tick: 326}
  task_30: {agent: agent_0, tick: 195}
  task_31: {agent: agent_6, tick: 252}
  task_32: {agent: agent_9, tick: 298}
  task_33: {agent: agent_6, tick: 374}
  task_34: {agent: agent_3, tick: 366}
  task_35: {agent: agent_2, tick: 148}
  task_36: {agent: agent_6, tick: 193}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_2, tick: 378}
  task_39: {agent: agent_0, tick: 389}
  task_40: {agent: agent_2, tick: 46}
  task_41: {agent: agent_6, tick: 110}
  task_42: {agent: agent_0, tick: 321}
  task_43: {agent: agent_7, tick: 312}
  task_44: {agent: agent_7, tick: 233}
  task_45: {agent: agent_7, tick: 382}
  task_46: {agent: agent_5, tick: 176}
  task_47: {agent: agent_0, tick: 261}
  task_48: {agent: agent_5, tick: 107}
  task_49: {agent: agent_3, tick: 215}
wall_time_s: 0.187352927
