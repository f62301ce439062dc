mission: problem_1
approach: adaptive
seed: 112019
makespan_ticks: 427
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 198, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 328, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 1, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 426}
  task_1: {agent: agent_0, tick: 315}
  task_2: {agent: agent_6, tick: 193}
  task_3: {agent: agent_1, tick: 262}
  task_4: {agent: agent_6, tick: 174}
  task_5: {agent: agent_3, tick: 419}
  task_6: {agent: agent_5, tick: 199}
  task_7: {agent: agent_1, tick: 104}
  task_8: {agent: agent_5, tick: 379}
  task_9: {agent: agent_3, tick: 223}
  task_10: {agent: agent_2, tick: 377}
  task_11: {agent: agent_6, tick: 68}
  task_12: {agent: agent_2, tick: 254}
  task_13: {agent: agent_4, tick: 152}
  task_14: {agent: agent_8, tick: 110}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_5, tick: 132}
  task_17: {agent: agent_6, tick: 310}
  task_18: {agent: agent_7, tick: 378}
  task_19: {agent: agent_5, tick: 303}
  task_20: {agent: agent_0, tick: 380}
  task_21: {agent: agent_3, tick: 130}
  task_22: {agent: agent_2, tick: 355}
  task_23: {agent: agent_6, tick: 272}
  task_24: {agent: agent_7, tick: 197}
  task_25: {agent: agent_8, tick: 139}
  task_26: {agent: agent_3, tick: 317}
  task_27: {agent: agent_6, tick: 127}
  task_28: {agent: agent_0, tick: 253}
  task_29: {agent: agent_3, tick: 170}
  task_30: {agent: agent_0, tick: 156}
  task_31: {agent: agent_7, tick: 292}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_2, tick: 118}
  task_34: {agent: agent_5, tick: 108}
  task_35: {agent: agent_5, tick: 231}
  task_36: {agent: agent_4, tick: 104}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_0, tick: 76}
  task_39: {agent: agent_9, tick: 257}
  task_40: {agent: agent_9, tick: 114}
  task_41: {agent: agent_6, tick: 362}
  task_42: {agent: agent_0, tick: 121}
  task_43: {agent: agent_7, tick: 141}
  task_44: {agent: agent_8, tick: 246}
  task_45: {agent: agent_8, tick: 381}
  task_46: {agent: agent_8, tick: 303}
  task_47: {agent: agent_2, tick: 72}
  task_48: {agent: agent_3, tick: 380}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.28382092
