mission: problem_1
approach: adaptive
seed: 111007
makespan_ticks: 335
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 81, repaired_by: agents, cause: injected, kind: partial, capability: lidar}
replans: {planner: 0, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 258}
  task_1: {agent: agent_5, tick: 141}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_1, tick: 143}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_0, tick: 108}
  task_6: {agent: agent_2, tick: 233}
  task_7: {agent: agent_2, tick: 284}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 246}
  task_10: {agent: agent_3, tick: 223}
  task_11: {agent: agent_5, tick: 310}
  task_12: {agent: agent_3, tick: 315}
  task_13: {agent: agent_4, tick: 212}
  task_14: {agent: agent_7, tick: 246}
  task_15: {agent: agent_5, tick: 233}
  task_16: {agent: agent_3, tick: 113}
  task_17: {agent: agent_9, tick: 294}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_8, tick: 150}
  task_20: {agent: agent_9, tick: 178}
  task_21: {agent: agent_2, tick: 86}
  task_22: {agent: agent_3, tick: 201}
  task_23: {agent: agent_1, tick: 246}
  task_24: {agent: agent_7, tick: 108}
  task_25: {agent: agent_7, tick: 275}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_5, tick: 285}
  task_29: {agent: agent_1, tick: 180}
  task_30: {agent: agent_9, tick: 95}
  task_31: {agent: agent_8, tick: 308}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 147}
  task_34: {agent: agent_3, tick: 89}
  task_35: {agent: agent_2, tick: 198}
  task_36: {agent: agent_4, tick: 256}
  task_37: {agent: agent_1, tick: 334}
  task_38: {agent: agent_0, tick: 213}
  task_39: {agent: agent_0, tick: 312}
  task_40: {agent: agent_2, tick: 315}
  task_41: {agent: agent_6, tick: 265}
  task_42: {agent: agent_0, tick: 154}
  task_43: {agent: agent_7, tick: 179}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 107}
  task_46: {agent: agent_6, tick: 98}
  task_47: {agent: agent_2, tick: 116}
  task_48: {agent: agent_4, tick: 118}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.092263987
