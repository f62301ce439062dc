mission: problem_1
approach: planner
seed: 112005
makespan_ticks: 360
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 68, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_5, tick: 183, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 301}
  task_1: {agent: agent_4, tick: 120}
  task_2: {agent: agent_9, tick: 179}
  task_3: {agent: agent_1, tick: 317}
  task_4: {agent: agent_0, tick: 194}
  task_5: {agent: agent_1, tick: 235}
  task_6: {agent: agent_3, tick: 146}
  task_7: {agent: agent_4, tick: 300}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_6, tick: 222}
  task_10: {agent: agent_3, tick: 355}
  task_11: {agent: agent_8, tick: 166}
  task_12: {agent: agent_2, tick: 241}
  task_13: {agent: agent_4, tick: 353}
  task_14: {agent: agent_3, tick: 275}
  task_15: {agent: agent_5, tick: 124}
  task_16: {agent: agent_5, tick: 225}
  task_17: {agent: agent_6, tick: 293}
  task_18: {agent: agent_7, tick: 328}
  task_19: {agent: agent_7, tick: 178}
  task_20: {agent: agent_2, tick: 138}
  task_21: {agent: agent_6, tick: 119}
  task_22: {agent: agent_3, tick: 334}
  task_23: {agent: agent_6, tick: 309}
  task_24: {agent: agent_8, tick: 359}
  task_25: {agent: agent_8, tick: 265}
  task_26: {agent: agent_1, tick: 132}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_4, tick: 181}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_5, tick: 310}
  task_32: {agent: agent_9, tick: 155}
  task_33: {agent: agent_6, tick: 166}
  task_34: {agent: agent_5, tick: 261}
  task_35: {agent: agent_2, tick: 358}
  task_36: {agent: agent_0, tick: 258}
  task_37: {agent: agent_0, tick: 309}
  task_38: {agent: agent_0, tick: 143}
  task_39: {agent: agent_9, tick: 332}
  task_40: {agent: agent_9, tick: 230}
  task_41: {agent: agent_5, tick: 354}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_8, tick: 112}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_7, tick: 241}
  task_46: {agent: agent_6, tick: 38}
  task_47: {agent: agent_6, tick: 64}
  task_48: {agent: agent_1, tick: 196}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.374309523
