mission: problem_1
approach: adaptive
seed: 111002
makespan_ticks: 367
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 85, repaired_by: agents, cause: injected, kind: partial, capability: lidar}
replans: {planner: 0, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 62}
  task_1: {agent: agent_1, tick: 130}
  task_2: {agent: agent_9, tick: 223}
  task_3: {agent: agent_4, tick: 277}
  task_4: {agent: agent_1, tick: 366}
  task_5: {agent: agent_4, tick: 195}
  task_6: {agent: agent_2, tick: 209}
  task_7: {agent: agent_2, tick: 260}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 62}
  task_10: {agent: agent_3, tick: 153}
  task_11: {agent: agent_8, tick: 266}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_3, tick: 205}
  task_14: {agent: agent_3, tick: 72}
  task_15: {agent: agent_8, tick: 143}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_9, tick: 309}
  task_18: {agent: agent_5, tick: 220}
  task_19: {agent: agent_7, tick: 158}
  task_20: {agent: agent_9, tick: 184}
  task_21: {agent: agent_5, tick: 141}
  task_22: {agent: agent_3, tick: 131}
  task_23: {agent: agent_6, tick: 221}
  task_24: {agent: agent_3, tick: 293}
  task_25: {agent: agent_7, tick: 237}
  task_26: {agent: agent_1, tick: 255}
  task_27: {agent: agent_6, tick: 184}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_5, tick: 241}
  task_30: {agent: agent_2, tick: 159}
  task_31: {agent: agent_6, tick: 307}
  task_32: {agent: agent_6, tick: 69}
  task_33: {agent: agent_5, tick: 288}
  task_34: {agent: agent_2, tick: 343}
  task_35: {agent: agent_3, tick: 255}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_1, tick: 334}
  task_38: {agent: agent_4, tick: 165}
  task_39: {agent: agent_2, tick: 101}
  task_40: {agent: agent_2, tick: 291}
  task_41: {agent: agent_6, tick: 276}
  task_42: {agent: agent_9, tick: 111}
  task_43: {agent: agent_8, tick: 213}
  task_44: {agent: agent_6, tick: 96}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_5, tick: 165}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_1, tick: 193}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.092395803
