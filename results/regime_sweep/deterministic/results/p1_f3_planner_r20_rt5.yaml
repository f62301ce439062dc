mission: problem_1
approach: planner
seed: 113020
makespan_ticks: 472
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 76, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 146, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 317, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 270}
  task_1: {agent: agent_3, tick: 335}
  task_2: {agent: agent_0, tick: 139}
  task_3: {agent: agent_0, tick: 291}
  task_4: {agent: agent_1, tick: 275}
  task_5: {agent: agent_4, tick: 459}
  task_6: {agent: agent_5, tick: 344}
  task_7: {agent: agent_5, tick: 235}
  task_8: {agent: agent_3, tick: 387}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_5, tick: 138}
  task_11: {agent: agent_8, tick: 76}
  task_12: {agent: agent_5, tick: 66}
  task_13: {agent: agent_5, tick: 398}
  task_14: {agent: agent_6, tick: 390}
  task_15: {agent: agent_7, tick: 394}
  task_16: {agent: agent_7, tick: 212}
  task_17: {agent: agent_9, tick: 381}
  task_18: {agent: agent_3, tick: 269}
  task_19: {agent: agent_3, tick: 470}
  task_20: {agent: agent_0, tick: 400}
  task_21: {agent: agent_3, tick: 143}
  task_22: {agent: agent_2, tick: 130}
  task_23: {agent: agent_1, tick: 190}
  task_24: {agent: agent_5, tick: 302}
  task_25: {agent: agent_6, tick: 419}
  task_26: {agent: agent_0, tick: 471}
  task_27: {agent: agent_6, tick: 228}
  task_28: {agent: agent_1, tick: 252}
  task_29: {agent: agent_1, tick: 96}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_6, tick: 303}
  task_32: {agent: agent_0, tick: 215}
  task_33: {agent: agent_3, tick: 225}
  task_34: {agent: agent_6, tick: 172}
  task_35: {agent: agent_5, tick: 264}
  task_36: {agent: agent_0, tick: 73}
  task_37: {agent: agent_5, tick: 457}
  task_38: {agent: agent_4, tick: 226}
  task_39: {agent: agent_9, tick: 242}
  task_40: {agent: agent_0, tick: 86}
  task_41: {agent: agent_6, tick: 272}
  task_42: {agent: agent_9, tick: 66}
  task_43: {agent: agent_7, tick: 313}
  task_44: {agent: agent_7, tick: 427}
  task_45: {agent: agent_7, tick: 112}
  task_46: {agent: agent_3, tick: 177}
  task_47: {agent: agent_9, tick: 117}
  task_48: {agent: agent_4, tick: 420}
  task_49: {agent: agent_7, tick: 469}
wall_time_s: 0.322179542
