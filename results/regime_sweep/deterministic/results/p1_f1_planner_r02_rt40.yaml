mission: problem_1
approach: planner
seed: 111002
makespan_ticks: 382
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 85, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 62}
  task_1: {agent: agent_5, tick: 157}
  task_2: {agent: agent_9, tick: 283}
  task_3: {agent: agent_1, tick: 376}
  task_4: {agent: agent_4, tick: 231}
  task_5: {agent: agent_6, tick: 297}
  task_6: {agent: agent_2, tick: 243}
  task_7: {agent: agent_1, tick: 190}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 62}
  task_10: {agent: agent_3, tick: 196}
  task_11: {agent: agent_8, tick: 291}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_1, tick: 243}
  task_14: {agent: agent_3, tick: 72}
  task_15: {agent: agent_7, tick: 350}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_9, tick: 369}
  task_18: {agent: agent_8, tick: 368}
  task_19: {agent: agent_7, tick: 196}
  task_20: {agent: agent_9, tick: 232}
  task_21: {agent: agent_6, tick: 232}
  task_22: {agent: agent_3, tick: 174}
  task_23: {agent: agent_3, tick: 366}
  task_24: {agent: agent_7, tick: 254}
  task_25: {agent: agent_8, tick: 210}
  task_26: {agent: agent_4, tick: 312}
  task_27: {agent: agent_2, tick: 381}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_6, tick: 165}
  task_30: {agent: agent_9, tick: 267}
  task_31: {agent: agent_3, tick: 338}
  task_32: {agent: agent_6, tick: 69}
  task_33: {agent: agent_5, tick: 352}
  task_34: {agent: agent_2, tick: 326}
  task_35: {agent: agent_2, tick: 208}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 200}
  task_38: {agent: agent_6, tick: 353}
  task_39: {agent: agent_2, tick: 154}
  task_40: {agent: agent_2, tick: 274}
  task_41: {agent: agent_3, tick: 307}
  task_42: {agent: agent_9, tick: 159}
  task_43: {agent: agent_5, tick: 236}
  task_44: {agent: agent_5, tick: 285}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_6, tick: 256}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 375}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.170395817
