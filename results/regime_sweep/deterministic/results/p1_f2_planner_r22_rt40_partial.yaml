mission: problem_1
approach: planner
seed: 112022
makespan_ticks: 435
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 116, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_2, tick: 253, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 328}
  task_1: {agent: agent_0, tick: 328}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_0, tick: 240}
  task_4: {agent: agent_2, tick: 433}
  task_5: {agent: agent_1, tick: 389}
  task_6: {agent: agent_2, tick: 43}
  task_7: {agent: agent_4, tick: 369}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 235}
  task_10: {agent: agent_2, tick: 92}
  task_11: {agent: agent_8, tick: 313}
  task_12: {agent: agent_2, tick: 387}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_7, tick: 222}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_3, tick: 324}
  task_17: {agent: agent_6, tick: 434}
  task_18: {agent: agent_6, tick: 201}
  task_19: {agent: agent_7, tick: 363}
  task_20: {agent: agent_0, tick: 100}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_3, tick: 239}
  task_23: {agent: agent_5, tick: 310}
  task_24: {agent: agent_7, tick: 420}
  task_25: {agent: agent_8, tick: 399}
  task_26: {agent: agent_1, tick: 247}
  task_27: {agent: agent_3, tick: 416}
  task_28: {agent: agent_5, tick: 232}
  task_29: {agent: agent_4, tick: 213}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_3, tick: 86}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 410}
  task_34: {agent: agent_3, tick: 361}
  task_35: {agent: agent_2, tick: 210}
  task_36: {agent: agent_4, tick: 422}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_0, tick: 431}
  task_39: {agent: agent_9, tick: 200}
  task_40: {agent: agent_9, tick: 429}
  task_41: {agent: agent_3, tick: 55}
  task_42: {agent: agent_0, tick: 372}
  task_43: {agent: agent_6, tick: 344}
  task_44: {agent: agent_8, tick: 113}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_6, tick: 84}
  task_47: {agent: agent_9, tick: 341}
  task_48: {agent: agent_1, tick: 349}
  task_49: {agent: agent_8, tick: 196}
wall_time_s: 0.367316012
