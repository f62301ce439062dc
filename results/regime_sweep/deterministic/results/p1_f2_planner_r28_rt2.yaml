mission: problem_1
approach: planner
seed: 112028
makespan_ticks: 385
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 101, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_9, tick: 252, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 154}
  task_1: {agent: agent_4, tick: 253}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_0, tick: 235}
  task_4: {agent: agent_6, tick: 206}
  task_5: {agent: agent_4, tick: 100}
  task_6: {agent: agent_6, tick: 289}
  task_7: {agent: agent_1, tick: 318}
  task_8: {agent: agent_2, tick: 207}
  task_9: {agent: agent_7, tick: 59}
  task_10: {agent: agent_3, tick: 69}
  task_11: {agent: agent_8, tick: 309}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_1, tick: 155}
  task_14: {agent: agent_8, tick: 132}
  task_15: {agent: agent_6, tick: 198}
  task_16: {agent: agent_8, tick: 81}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_8, tick: 250}
  task_19: {agent: agent_7, tick: 382}
  task_20: {agent: agent_9, tick: 221}
  task_21: {agent: agent_2, tick: 287}
  task_22: {agent: agent_3, tick: 173}
  task_23: {agent: agent_3, tick: 378}
  task_24: {agent: agent_7, tick: 311}
  task_25: {agent: agent_3, tick: 102}
  task_26: {agent: agent_4, tick: 232}
  task_27: {agent: agent_3, tick: 302}
  task_28: {agent: agent_0, tick: 84}
  task_29: {agent: agent_4, tick: 381}
  task_30: {agent: agent_6, tick: 228}
  task_31: {agent: agent_8, tick: 341}
  task_32: {agent: agent_0, tick: 158}
  task_33: {agent: agent_2, tick: 333}
  task_34: {agent: agent_3, tick: 247}
  task_35: {agent: agent_6, tick: 318}
  task_36: {agent: agent_1, tick: 200}
  task_37: {agent: agent_1, tick: 250}
  task_38: {agent: agent_4, tick: 316}
  task_39: {agent: agent_6, tick: 384}
  task_40: {agent: agent_2, tick: 107}
  task_41: {agent: agent_3, tick: 347}
  task_42: {agent: agent_0, tick: 326}
  task_43: {agent: agent_7, tick: 149}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 220}
  task_46: {agent: agent_6, tick: 65}
  task_47: {agent: agent_6, tick: 45}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.247727682
