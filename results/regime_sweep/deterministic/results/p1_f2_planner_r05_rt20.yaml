mission: problem_1
approach: planner
seed: 112005
makespan_ticks: 429
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 68, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 277, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 263}
  task_1: {agent: agent_2, tick: 105}
  task_2: {agent: agent_6, tick: 401}
  task_3: {agent: agent_6, tick: 219}
  task_4: {agent: agent_6, tick: 256}
  task_5: {agent: agent_1, tick: 326}
  task_6: {agent: agent_2, tick: 167}
  task_7: {agent: agent_1, tick: 179}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 199}
  task_10: {agent: agent_5, tick: 427}
  task_11: {agent: agent_5, tick: 228}
  task_12: {agent: agent_2, tick: 247}
  task_13: {agent: agent_5, tick: 356}
  task_14: {agent: agent_7, tick: 114}
  task_15: {agent: agent_6, tick: 381}
  task_16: {agent: agent_5, tick: 278}
  task_17: {agent: agent_9, tick: 378}
  task_18: {agent: agent_5, tick: 148}
  task_19: {agent: agent_7, tick: 425}
  task_20: {agent: agent_9, tick: 144}
  task_21: {agent: agent_2, tick: 428}
  task_22: {agent: agent_3, tick: 423}
  task_23: {agent: agent_3, tick: 250}
  task_24: {agent: agent_7, tick: 354}
  task_25: {agent: agent_5, tick: 395}
  task_26: {agent: agent_1, tick: 405}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_5, tick: 169}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_3, tick: 222}
  task_32: {agent: agent_2, tick: 358}
  task_33: {agent: agent_6, tick: 138}
  task_34: {agent: agent_3, tick: 174}
  task_35: {agent: agent_2, tick: 196}
  task_36: {agent: agent_4, tick: 158}
  task_37: {agent: agent_4, tick: 209}
  task_38: {agent: agent_4, tick: 424}
  task_39: {agent: agent_9, tick: 199}
  task_40: {agent: agent_9, tick: 277}
  task_41: {agent: agent_3, tick: 132}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_8, tick: 139}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_7, tick: 218}
  task_46: {agent: agent_6, tick: 38}
  task_47: {agent: agent_6, tick: 64}
  task_48: {agent: agent_4, tick: 360}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.271927863
