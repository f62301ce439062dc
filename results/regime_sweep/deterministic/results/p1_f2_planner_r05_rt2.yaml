mission: problem_1
approach: planner
seed: 112005
makespan_ticks: 379
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 68, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 259, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 245}
  task_1: {agent: agent_2, tick: 87}
  task_2: {agent: agent_2, tick: 346}
  task_3: {agent: agent_6, tick: 201}
  task_4: {agent: agent_6, tick: 238}
  task_5: {agent: agent_1, tick: 331}
  task_6: {agent: agent_2, tick: 149}
  task_7: {agent: agent_1, tick: 161}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 172}
  task_10: {agent: agent_5, tick: 369}
  task_11: {agent: agent_5, tick: 210}
  task_12: {agent: agent_2, tick: 229}
  task_13: {agent: agent_6, tick: 378}
  task_14: {agent: agent_7, tick: 96}
  task_15: {agent: agent_8, tick: 253}
  task_16: {agent: agent_5, tick: 260}
  task_17: {agent: agent_9, tick: 335}
  task_18: {agent: agent_5, tick: 130}
  task_19: {agent: agent_7, tick: 279}
  task_20: {agent: agent_9, tick: 120}
  task_21: {agent: agent_3, tick: 346}
  task_22: {agent: agent_5, tick: 348}
  task_23: {agent: agent_3, tick: 232}
  task_24: {agent: agent_7, tick: 337}
  task_25: {agent: agent_6, tick: 322}
  task_26: {agent: agent_4, tick: 288}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_5, tick: 151}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_3, tick: 204}
  task_32: {agent: agent_2, tick: 322}
  task_33: {agent: agent_6, tick: 120}
  task_34: {agent: agent_3, tick: 156}
  task_35: {agent: agent_2, tick: 178}
  task_36: {agent: agent_4, tick: 140}
  task_37: {agent: agent_4, tick: 191}
  task_38: {agent: agent_1, tick: 302}
  task_39: {agent: agent_9, tick: 174}
  task_40: {agent: agent_9, tick: 252}
  task_41: {agent: agent_3, tick: 114}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_8, tick: 112}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_7, tick: 200}
  task_46: {agent: agent_6, tick: 38}
  task_47: {agent: agent_6, tick: 64}
  task_48: {agent: agent_4, tick: 351}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.253377683
