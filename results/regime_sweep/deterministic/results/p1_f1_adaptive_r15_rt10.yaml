mission: problem_1
approach: adaptive
seed: 111015
makespan_ticks: 368
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 85, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 312}
  task_1: {agent: agent_5, tick: 240}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_4, tick: 338}
  task_4: {agent: agent_1, tick: 363}
  task_5: {agent: agent_0, tick: 260}
  task_6: {agent: agent_6, tick: 280}
  task_7: {agent: agent_0, tick: 181}
  task_8: {agent: agent_5, tick: 218}
  task_9: {agent: agent_3, tick: 142}
  task_10: {agent: agent_5, tick: 364}
  task_11: {agent: agent_3, tick: 81}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_8, tick: 280}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_3, tick: 359}
  task_17: {agent: agent_9, tick: 312}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_8, tick: 207}
  task_20: {agent: agent_0, tick: 74}
  task_21: {agent: agent_6, tick: 184}
  task_22: {agent: agent_6, tick: 359}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_5, tick: 308}
  task_25: {agent: agent_8, tick: 310}
  task_26: {agent: agent_5, tick: 162}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 156}
  task_29: {agent: agent_1, tick: 320}
  task_30: {agent: agent_6, tick: 230}
  task_31: {agent: agent_3, tick: 274}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 125}
  task_34: {agent: agent_3, tick: 225}
  task_35: {agent: agent_2, tick: 84}
  task_36: {agent: agent_1, tick: 133}
  task_37: {agent: agent_4, tick: 223}
  task_38: {agent: agent_1, tick: 255}
  task_39: {agent: agent_0, tick: 367}
  task_40: {agent: agent_9, tick: 367}
  task_41: {agent: agent_3, tick: 318}
  task_42: {agent: agent_9, tick: 151}
  task_43: {agent: agent_7, tick: 301}
  task_44: {agent: agent_7, tick: 222}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_7, tick: 160}
  task_47: {agent: agent_9, tick: 200}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_7, tick: 359}
wall_time_s: 0.428921248
