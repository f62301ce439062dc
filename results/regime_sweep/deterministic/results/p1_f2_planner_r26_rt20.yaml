mission: problem_1
approach: planner
seed: 112026
makespan_ticks: 455
tick_s: 1.0
failures:
  - {agent: agent_1, tick: 85, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 264, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 85}
  task_1: {agent: agent_4, tick: 357}
  task_2: {agent: agent_2, tick: 60}
  task_3: {agent: agent_0, tick: 182}
  task_4: {agent: agent_2, tick: 41}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_3, tick: 375}
  task_7: {agent: agent_0, tick: 448}
  task_8: {agent: agent_3, tick: 183}
  task_9: {agent: agent_8, tick: 161}
  task_10: {agent: agent_2, tick: 159}
  task_11: {agent: agent_8, tick: 335}
  task_12: {agent: agent_2, tick: 353}
  task_13: {agent: agent_4, tick: 229}
  task_14: {agent: agent_7, tick: 143}
  task_15: {agent: agent_8, tick: 242}
  task_16: {agent: agent_7, tick: 71}
  task_17: {agent: agent_9, tick: 381}
  task_18: {agent: agent_8, tick: 412}
  task_19: {agent: agent_7, tick: 355}
  task_20: {agent: agent_9, tick: 202}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_2, tick: 219}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_3, tick: 340}
  task_25: {agent: agent_7, tick: 434}
  task_26: {agent: agent_2, tick: 433}
  task_27: {agent: agent_5, tick: 323}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_5, tick: 406}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_8, tick: 47}
  task_32: {agent: agent_0, tick: 72}
  task_33: {agent: agent_5, tick: 454}
  task_34: {agent: agent_3, tick: 451}
  task_35: {agent: agent_3, tick: 301}
  task_36: {agent: agent_0, tick: 371}
  task_37: {agent: agent_4, tick: 177}
  task_38: {agent: agent_6, tick: 181}
  task_39: {agent: agent_6, tick: 244}
  task_40: {agent: agent_9, tick: 65}
  task_41: {agent: agent_5, tick: 231}
  task_42: {agent: agent_9, tick: 253}
  task_43: {agent: agent_7, tick: 241}
  task_44: {agent: agent_8, tick: 128}
  task_45: {agent: agent_3, tick: 230}
  task_46: {agent: agent_6, tick: 84}
  task_47: {agent: agent_0, tick: 221}
  task_48: {agent: agent_4, tick: 420}
  task_49: {agent: agent_8, tick: 312}
wall_time_s: 0.246513825
