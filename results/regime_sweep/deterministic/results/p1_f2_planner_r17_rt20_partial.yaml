mission: problem_1
approach: planner
seed: 112017
makespan_ticks: 419
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 81, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 153, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 152}
  task_1: {agent: agent_2, tick: 135}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_5, tick: 305}
  task_4: {agent: agent_5, tick: 214}
  task_5: {agent: agent_0, tick: 323}
  task_6: {agent: agent_6, tick: 227}
  task_7: {agent: agent_1, tick: 324}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 294}
  task_10: {agent: agent_3, tick: 365}
  task_11: {agent: agent_8, tick: 400}
  task_12: {agent: agent_5, tick: 148}
  task_13: {agent: agent_4, tick: 274}
  task_14: {agent: agent_3, tick: 285}
  task_15: {agent: agent_8, tick: 252}
  task_16: {agent: agent_6, tick: 134}
  task_17: {agent: agent_9, tick: 288}
  task_18: {agent: agent_8, tick: 341}
  task_19: {agent: agent_7, tick: 357}
  task_20: {agent: agent_2, tick: 395}
  task_21: {agent: agent_6, tick: 333}
  task_22: {agent: agent_3, tick: 343}
  task_23: {agent: agent_5, tick: 407}
  task_24: {agent: agent_7, tick: 286}
  task_25: {agent: agent_3, tick: 399}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 212}
  task_28: {agent: agent_4, tick: 358}
  task_29: {agent: agent_5, tick: 342}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_3, tick: 132}
  task_32: {agent: agent_9, tick: 384}
  task_33: {agent: agent_6, tick: 406}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_4, tick: 226}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 220}
  task_39: {agent: agent_2, tick: 313}
  task_40: {agent: agent_0, tick: 405}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_0, tick: 291}
  task_43: {agent: agent_8, tick: 152}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 418}
  task_46: {agent: agent_6, tick: 357}
  task_47: {agent: agent_0, tick: 230}
  task_48: {agent: agent_2, tick: 244}
  task_49: {agent: agent_7, tick: 193}
wall_time_s: 0.909679408
