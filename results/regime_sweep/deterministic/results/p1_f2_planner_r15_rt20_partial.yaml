mission: problem_1
approach: planner
seed: 112015
makespan_ticks: 404
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 110, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_6, tick: 236, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 331}
  task_1: {agent: agent_4, tick: 401}
  task_2: {agent: agent_2, tick: 160}
  task_3: {agent: agent_4, tick: 232}
  task_4: {agent: agent_2, tick: 41}
  task_5: {agent: agent_1, tick: 393}
  task_6: {agent: agent_3, tick: 72}
  task_7: {agent: agent_5, tick: 399}
  task_8: {agent: agent_5, tick: 235}
  task_9: {agent: agent_6, tick: 216}
  task_10: {agent: agent_3, tick: 393}
  task_11: {agent: agent_8, tick: 265}
  task_12: {agent: agent_5, tick: 177}
  task_13: {agent: agent_3, tick: 160}
  task_14: {agent: agent_7, tick: 374}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_8, tick: 188}
  task_17: {agent: agent_2, tick: 402}
  task_18: {agent: agent_7, tick: 157}
  task_19: {agent: agent_8, tick: 398}
  task_20: {agent: agent_9, tick: 319}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_3, tick: 371}
  task_23: {agent: agent_1, tick: 208}
  task_24: {agent: agent_7, tick: 311}
  task_25: {agent: agent_7, tick: 403}
  task_26: {agent: agent_1, tick: 348}
  task_27: {agent: agent_6, tick: 368}
  task_28: {agent: agent_4, tick: 338}
  task_29: {agent: agent_0, tick: 222}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_6, tick: 401}
  task_32: {agent: agent_9, tick: 206}
  task_33: {agent: agent_6, tick: 160}
  task_34: {agent: agent_2, tick: 332}
  task_35: {agent: agent_5, tick: 108}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_0, tick: 387}
  task_39: {agent: agent_9, tick: 373}
  task_40: {agent: agent_2, tick: 83}
  task_41: {agent: agent_6, tick: 320}
  task_42: {agent: agent_9, tick: 111}
  task_43: {agent: agent_5, tick: 331}
  task_44: {agent: agent_8, tick: 67}
  task_45: {agent: agent_5, tick: 58}
  task_46: {agent: agent_6, tick: 84}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.254902111
