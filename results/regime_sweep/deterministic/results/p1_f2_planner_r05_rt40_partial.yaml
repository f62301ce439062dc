mission: problem_1
approach: planner
seed: 112005
makespan_ticks: 440
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 68, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_5, tick: 221, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 377}
  task_1: {agent: agent_4, tick: 158}
  task_2: {agent: agent_9, tick: 217}
  task_3: {agent: agent_1, tick: 439}
  task_4: {agent: agent_0, tick: 270}
  task_5: {agent: agent_1, tick: 357}
  task_6: {agent: agent_3, tick: 184}
  task_7: {agent: agent_4, tick: 376}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_6, tick: 298}
  task_10: {agent: agent_3, tick: 431}
  task_11: {agent: agent_8, tick: 213}
  task_12: {agent: agent_2, tick: 317}
  task_13: {agent: agent_4, tick: 429}
  task_14: {agent: agent_3, tick: 351}
  task_15: {agent: agent_5, tick: 167}
  task_16: {agent: agent_5, tick: 301}
  task_17: {agent: agent_6, tick: 369}
  task_18: {agent: agent_7, tick: 404}
  task_19: {agent: agent_7, tick: 216}
  task_20: {agent: agent_2, tick: 176}
  task_21: {agent: agent_6, tick: 157}
  task_22: {agent: agent_3, tick: 410}
  task_23: {agent: agent_6, tick: 385}
  task_24: {agent: agent_8, tick: 435}
  task_25: {agent: agent_8, tick: 341}
  task_26: {agent: agent_1, tick: 170}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_4, tick: 219}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_5, tick: 386}
  task_32: {agent: agent_9, tick: 193}
  task_33: {agent: agent_6, tick: 204}
  task_34: {agent: agent_5, tick: 337}
  task_35: {agent: agent_2, tick: 434}
  task_36: {agent: agent_0, tick: 334}
  task_37: {agent: agent_0, tick: 385}
  task_38: {agent: agent_0, tick: 181}
  task_39: {agent: agent_9, tick: 408}
  task_40: {agent: agent_9, tick: 306}
  task_41: {agent: agent_5, tick: 430}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_8, tick: 159}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_7, tick: 317}
  task_46: {agent: agent_6, tick: 38}
  task_47: {agent: agent_6, tick: 64}
  task_48: {agent: agent_1, tick: 317}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.420339625
