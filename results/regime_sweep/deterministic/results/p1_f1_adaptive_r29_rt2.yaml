mission: problem_1
approach: adaptive
seed: 111029
makespan_ticks: 355
tick_s: 1.0
failures:
  - {agent: agent_7, tick: 171, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 82}
  task_1: {agent: agent_2, tick: 32}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_4, tick: 158}
  task_4: {agent: agent_0, tick: 309}
  task_5: {agent: agent_1, tick: 228}
  task_6: {agent: agent_3, tick: 164}
  task_7: {agent: agent_0, tick: 152}
  task_8: {agent: agent_2, tick: 198}
  task_9: {agent: agent_8, tick: 113}
  task_10: {agent: agent_2, tick: 317}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_2, tick: 247}
  task_13: {agent: agent_0, tick: 218}
  task_14: {agent: agent_6, tick: 322}
  task_15: {agent: agent_8, tick: 269}
  task_16: {agent: agent_5, tick: 149}
  task_17: {agent: agent_9, tick: 325}
  task_18: {agent: agent_3, tick: 307}
  task_19: {agent: agent_5, tick: 318}
  task_20: {agent: agent_2, tick: 149}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_6, tick: 293}
  task_23: {agent: agent_4, tick: 277}
  task_24: {agent: agent_5, tick: 247}
  task_25: {agent: agent_6, tick: 352}
  task_26: {agent: agent_1, tick: 126}
  task_27: {agent: agent_5, tick: 115}
  task_28: {agent: agent_4, tick: 237}
  task_29: {agent: agent_4, tick: 76}
  task_30: {agent: agent_0, tick: 331}
  task_31: {agent: agent_8, tick: 330}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_3, tick: 354}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 207}
  task_36: {agent: agent_4, tick: 354}
  task_37: {agent: agent_0, tick: 277}
  task_38: {agent: agent_1, tick: 284}
  task_39: {agent: agent_9, tick: 162}
  task_40: {agent: agent_9, tick: 241}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_3, tick: 232}
  task_44: {agent: agent_8, tick: 80}
  task_45: {agent: agent_7, tick: 131}
  task_46: {agent: agent_7, tick: 53}
  task_47: {agent: agent_6, tick: 89}
  task_48: {agent: agent_1, tick: 189}
  task_49: {agent: agent_8, tick: 152}
wall_time_s: 0.171740458
