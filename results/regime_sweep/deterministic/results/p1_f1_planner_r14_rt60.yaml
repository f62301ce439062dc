mission: problem_1
approach: planner
seed: 111014
makespan_ticks: 388
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 198, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 62}
  task_1: {agent: agent_1, tick: 196}
  task_2: {agent: agent_9, tick: 192}
  task_3: {agent: agent_3, tick: 381}
  task_4: {agent: agent_5, tick: 97}
  task_5: {agent: agent_1, tick: 350}
  task_6: {agent: agent_5, tick: 151}
  task_7: {agent: agent_2, tick: 71}
  task_8: {agent: agent_5, tick: 301}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_2, tick: 279}
  task_11: {agent: agent_3, tick: 191}
  task_12: {agent: agent_2, tick: 152}
  task_13: {agent: agent_2, tick: 382}
  task_14: {agent: agent_7, tick: 133}
  task_15: {agent: agent_8, tick: 317}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_0, tick: 367}
  task_18: {agent: agent_8, tick: 119}
  task_19: {agent: agent_5, tick: 385}
  task_20: {agent: agent_0, tick: 129}
  task_21: {agent: agent_6, tick: 115}
  task_22: {agent: agent_2, tick: 339}
  task_23: {agent: agent_6, tick: 302}
  task_24: {agent: agent_7, tick: 294}
  task_25: {agent: agent_7, tick: 96}
  task_26: {agent: agent_4, tick: 112}
  task_27: {agent: agent_3, tick: 163}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_5, tick: 53}
  task_30: {agent: agent_9, tick: 101}
  task_31: {agent: agent_6, tick: 340}
  task_32: {agent: agent_9, tick: 168}
  task_33: {agent: agent_6, tick: 162}
  task_34: {agent: agent_3, tick: 58}
  task_35: {agent: agent_2, tick: 100}
  task_36: {agent: agent_0, tick: 284}
  task_37: {agent: agent_1, tick: 135}
  task_38: {agent: agent_1, tick: 321}
  task_39: {agent: agent_9, tick: 332}
  task_40: {agent: agent_0, tick: 195}
  task_41: {agent: agent_3, tick: 114}
  task_42: {agent: agent_9, tick: 66}
  task_43: {agent: agent_8, tick: 387}
  task_44: {agent: agent_8, tick: 69}
  task_45: {agent: agent_7, tick: 357}
  task_46: {agent: agent_6, tick: 65}
  task_47: {agent: agent_6, tick: 45}
  task_48: {agent: agent_4, tick: 175}
  task_49: {agent: agent_6, tick: 382}
wall_time_s: 0.171476928
