mission: problem_1
approach: planner
seed: 112026
makespan_ticks: 401
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 85, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_5, tick: 257, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 85}
  task_1: {agent: agent_0, tick: 140}
  task_2: {agent: agent_2, tick: 60}
  task_3: {agent: agent_4, tick: 220}
  task_4: {agent: agent_2, tick: 41}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_5, tick: 195}
  task_7: {agent: agent_0, tick: 229}
  task_8: {agent: agent_2, tick: 293}
  task_9: {agent: agent_8, tick: 119}
  task_10: {agent: agent_3, tick: 340}
  task_11: {agent: agent_6, tick: 231}
  task_12: {agent: agent_2, tick: 342}
  task_13: {agent: agent_4, tick: 327}
  task_14: {agent: agent_3, tick: 203}
  task_15: {agent: agent_7, tick: 269}
  task_16: {agent: agent_7, tick: 71}
  task_17: {agent: agent_9, tick: 388}
  task_18: {agent: agent_8, tick: 166}
  task_19: {agent: agent_8, tick: 336}
  task_20: {agent: agent_9, tick: 242}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_3, tick: 318}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_5, tick: 160}
  task_25: {agent: agent_3, tick: 232}
  task_26: {agent: agent_0, tick: 371}
  task_27: {agent: agent_2, tick: 176}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_4, tick: 139}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_8, tick: 47}
  task_32: {agent: agent_0, tick: 72}
  task_33: {agent: agent_6, tick: 156}
  task_34: {agent: agent_6, tick: 326}
  task_35: {agent: agent_3, tick: 141}
  task_36: {agent: agent_5, tick: 293}
  task_37: {agent: agent_5, tick: 250}
  task_38: {agent: agent_1, tick: 197}
  task_39: {agent: agent_2, tick: 394}
  task_40: {agent: agent_9, tick: 65}
  task_41: {agent: agent_6, tick: 284}
  task_42: {agent: agent_9, tick: 170}
  task_43: {agent: agent_7, tick: 191}
  task_44: {agent: agent_5, tick: 400}
  task_45: {agent: agent_8, tick: 257}
  task_46: {agent: agent_6, tick: 84}
  task_47: {agent: agent_6, tick: 110}
  task_48: {agent: agent_1, tick: 270}
  task_49: {agent: agent_5, tick: 356}
wall_time_s: 0.356297305
