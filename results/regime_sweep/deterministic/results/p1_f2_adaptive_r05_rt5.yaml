mission: problem_1
approach: adaptive
seed: 112005
makespan_ticks: 383
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 68, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_8, tick: 278, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_6, tick: 185}
  task_1: {agent: agent_1, tick: 146}
  task_2: {agent: agent_9, tick: 159}
  task_3: {agent: agent_4, tick: 158}
  task_4: {agent: agent_5, tick: 132}
  task_5: {agent: agent_1, tick: 114}
  task_6: {agent: agent_5, tick: 235}
  task_7: {agent: agent_1, tick: 296}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_7, tick: 230}
  task_10: {agent: agent_5, tick: 322}
  task_11: {agent: agent_3, tick: 136}
  task_12: {agent: agent_6, tick: 244}
  task_13: {agent: agent_5, tick: 289}
  task_14: {agent: agent_7, tick: 133}
  task_15: {agent: agent_5, tick: 124}
  task_16: {agent: agent_3, tick: 281}
  task_17: {agent: agent_9, tick: 303}
  task_18: {agent: agent_7, tick: 277}
  task_19: {agent: agent_8, tick: 239}
  task_20: {agent: agent_9, tick: 120}
  task_21: {agent: agent_2, tick: 138}
  task_22: {agent: agent_5, tick: 382}
  task_23: {agent: agent_3, tick: 113}
  task_24: {agent: agent_8, tick: 168}
  task_25: {agent: agent_7, tick: 96}
  task_26: {agent: agent_1, tick: 210}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_4, tick: 288}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_3, tick: 86}
  task_32: {agent: agent_9, tick: 221}
  task_33: {agent: agent_2, tick: 184}
  task_34: {agent: agent_3, tick: 318}
  task_35: {agent: agent_2, tick: 274}
  task_36: {agent: agent_3, tick: 255}
  task_37: {agent: agent_5, tick: 196}
  task_38: {agent: agent_6, tick: 141}
  task_39: {agent: agent_6, tick: 296}
  task_40: {agent: agent_2, tick: 317}
  task_41: {agent: agent_3, tick: 190}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_8, tick: 112}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_6, tick: 341}
  task_46: {agent: agent_6, tick: 38}
  task_47: {agent: agent_6, tick: 64}
  task_48: {agent: agent_4, tick: 233}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.162225418
