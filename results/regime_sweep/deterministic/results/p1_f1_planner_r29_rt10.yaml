mission: problem_1
approach: planner
seed: 111029
makespan_ticks: 363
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
  task_4: {agent: agent_0, tick: 317}
  task_5: {agent: agent_1, tick: 277}
  task_6: {agent: agent_3, tick: 164}
  task_7: {agent: agent_0, tick: 152}
  task_8: {agent: agent_2, tick: 224}
  task_9: {agent: agent_8, tick: 113}
  task_10: {agent: agent_2, tick: 343}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_2, tick: 273}
  task_13: {agent: agent_0, tick: 226}
  task_14: {agent: agent_6, tick: 330}
  task_15: {agent: agent_8, tick: 277}
  task_16: {agent: agent_5, tick: 149}
  task_17: {agent: agent_9, tick: 333}
  task_18: {agent: agent_3, tick: 315}
  task_19: {agent: agent_5, tick: 326}
  task_20: {agent: agent_2, tick: 149}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_6, tick: 301}
  task_23: {agent: agent_4, tick: 285}
  task_24: {agent: agent_5, tick: 255}
  task_25: {agent: agent_6, tick: 360}
  task_26: {agent: agent_1, tick: 126}
  task_27: {agent: agent_5, tick: 115}
  task_28: {agent: agent_4, tick: 245}
  task_29: {agent: agent_4, tick: 76}
  task_30: {agent: agent_0, tick: 339}
  task_31: {agent: agent_8, tick: 338}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_3, tick: 362}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 215}
  task_36: {agent: agent_4, tick: 362}
  task_37: {agent: agent_0, tick: 285}
  task_38: {agent: agent_1, tick: 332}
  task_39: {agent: agent_9, tick: 162}
  task_40: {agent: agent_9, tick: 249}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_3, tick: 240}
  task_44: {agent: agent_8, tick: 80}
  task_45: {agent: agent_7, tick: 131}
  task_46: {agent: agent_7, tick: 53}
  task_47: {agent: agent_6, tick: 89}
  task_48: {agent: agent_1, tick: 237}
  task_49: {agent: agent_8, tick: 152}
wall_time_s: 0.202115869
