mission: problem_1
approach: planner
seed: 112001
makespan_ticks: 590
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 183, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_3, tick: 368, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 503}
  task_1: {agent: agent_1, tick: 335}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_0, tick: 362}
  task_4: {agent: agent_5, tick: 136}
  task_5: {agent: agent_3, tick: 523}
  task_6: {agent: agent_2, tick: 119}
  task_7: {agent: agent_4, tick: 518}
  task_8: {agent: agent_6, tick: 145}
  task_9: {agent: agent_8, tick: 146}
  task_10: {agent: agent_3, tick: 121}
  task_11: {agent: agent_5, tick: 307}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_1, tick: 127}
  task_14: {agent: agent_3, tick: 157}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_7, tick: 348}
  task_17: {agent: agent_2, tick: 334}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_7, tick: 158}
  task_20: {agent: agent_9, tick: 339}
  task_21: {agent: agent_5, tick: 90}
  task_22: {agent: agent_3, tick: 99}
  task_23: {agent: agent_2, tick: 295}
  task_24: {agent: agent_7, tick: 587}
  task_25: {agent: agent_7, tick: 493}
  task_26: {agent: agent_0, tick: 107}
  task_27: {agent: agent_5, tick: 552}
  task_28: {agent: agent_0, tick: 538}
  task_29: {agent: agent_4, tick: 76}
  task_30: {agent: agent_0, tick: 38}
  task_31: {agent: agent_5, tick: 339}
  task_32: {agent: agent_9, tick: 132}
  task_33: {agent: agent_2, tick: 580}
  task_34: {agent: agent_5, tick: 589}
  task_35: {agent: agent_2, tick: 84}
  task_36: {agent: agent_6, tick: 567}
  task_37: {agent: agent_1, tick: 75}
  task_38: {agent: agent_4, tick: 173}
  task_39: {agent: agent_9, tick: 522}
  task_40: {agent: agent_6, tick: 538}
  task_41: {agent: agent_5, tick: 503}
  task_42: {agent: agent_6, tick: 367}
  task_43: {agent: agent_8, tick: 519}
  task_44: {agent: agent_8, tick: 113}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_5, tick: 39}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 171}
  task_49: {agent: agent_8, tick: 184}
wall_time_s: 0.453524582
