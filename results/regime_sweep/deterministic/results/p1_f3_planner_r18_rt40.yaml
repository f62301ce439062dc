mission: problem_1
approach: planner
seed: 113018
makespan_ticks: 522
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 132, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 308, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 395, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 62}
  task_1: {agent: agent_0, tick: 202}
  task_2: {agent: agent_0, tick: 304}
  task_3: {agent: agent_1, tick: 494}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_2, tick: 303}
  task_6: {agent: agent_3, tick: 283}
  task_7: {agent: agent_4, tick: 239}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_7, tick: 116}
  task_10: {agent: agent_5, tick: 288}
  task_11: {agent: agent_7, tick: 215}
  task_12: {agent: agent_6, tick: 260}
  task_13: {agent: agent_4, tick: 383}
  task_14: {agent: agent_5, tick: 375}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_7, tick: 290}
  task_17: {agent: agent_9, tick: 253}
  task_18: {agent: agent_7, tick: 76}
  task_19: {agent: agent_7, tick: 495}
  task_20: {agent: agent_9, tick: 100}
  task_21: {agent: agent_6, tick: 94}
  task_22: {agent: agent_5, tick: 221}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_5, tick: 77}
  task_25: {agent: agent_5, tick: 256}
  task_26: {agent: agent_0, tick: 265}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_0, tick: 520}
  task_30: {agent: agent_0, tick: 288}
  task_31: {agent: agent_7, tick: 247}
  task_32: {agent: agent_0, tick: 482}
  task_33: {agent: agent_3, tick: 521}
  task_34: {agent: agent_5, tick: 480}
  task_35: {agent: agent_6, tick: 209}
  task_36: {agent: agent_4, tick: 116}
  task_37: {agent: agent_4, tick: 293}
  task_38: {agent: agent_0, tick: 119}
  task_39: {agent: agent_2, tick: 240}
  task_40: {agent: agent_9, tick: 443}
  task_41: {agent: agent_3, tick: 97}
  task_42: {agent: agent_2, tick: 109}
  task_43: {agent: agent_3, tick: 243}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_6, tick: 308}
  task_46: {agent: agent_3, tick: 473}
  task_47: {agent: agent_6, tick: 45}
  task_48: {agent: agent_1, tick: 247}
  task_49: {agent: agent_7, tick: 192}
wall_time_s: 0.322497723
