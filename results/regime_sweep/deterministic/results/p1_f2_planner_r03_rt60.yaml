mission: problem_1
approach: planner
seed: 112003
makespan_ticks: 554
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 87, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 238, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 199}
  task_1: {agent: agent_5, tick: 24}
  task_2: {agent: agent_2, tick: 38}
  task_3: {agent: agent_1, tick: 458}
  task_4: {agent: agent_0, tick: 450}
  task_5: {agent: agent_1, tick: 502}
  task_6: {agent: agent_2, tick: 332}
  task_7: {agent: agent_1, tick: 217}
  task_8: {agent: agent_5, tick: 75}
  task_9: {agent: agent_8, tick: 399}
  task_10: {agent: agent_3, tick: 481}
  task_11: {agent: agent_7, tick: 227}
  task_12: {agent: agent_2, tick: 413}
  task_13: {agent: agent_3, tick: 70}
  task_14: {agent: agent_8, tick: 524}
  task_15: {agent: agent_8, tick: 357}
  task_16: {agent: agent_8, tick: 473}
  task_17: {agent: agent_6, tick: 193}
  task_18: {agent: agent_5, tick: 477}
  task_19: {agent: agent_7, tick: 492}
  task_20: {agent: agent_9, tick: 228}
  task_21: {agent: agent_5, tick: 429}
  task_22: {agent: agent_3, tick: 541}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 421}
  task_25: {agent: agent_3, tick: 180}
  task_26: {agent: agent_5, tick: 227}
  task_27: {agent: agent_3, tick: 375}
  task_28: {agent: agent_1, tick: 355}
  task_29: {agent: agent_5, tick: 498}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_7, tick: 320}
  task_32: {agent: agent_0, tick: 427}
  task_33: {agent: agent_5, tick: 371}
  task_34: {agent: agent_3, tick: 319}
  task_35: {agent: agent_2, tick: 362}
  task_36: {agent: agent_3, tick: 432}
  task_37: {agent: agent_0, tick: 513}
  task_38: {agent: agent_0, tick: 205}
  task_39: {agent: agent_9, tick: 462}
  task_40: {agent: agent_0, tick: 531}
  task_41: {agent: agent_2, tick: 529}
  task_42: {agent: agent_0, tick: 351}
  task_43: {agent: agent_8, tick: 198}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 553}
  task_46: {agent: agent_7, tick: 83}
  task_47: {agent: agent_9, tick: 370}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.271114634
