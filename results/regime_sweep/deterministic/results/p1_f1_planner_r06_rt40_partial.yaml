mission: problem_1
approach: planner
seed: 111006
makespan_ticks: 360
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 101, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 290}
  task_1: {agent: agent_2, tick: 188}
  task_2: {agent: agent_9, tick: 260}
  task_3: {agent: agent_4, tick: 308}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_4, tick: 352}
  task_6: {agent: agent_2, tick: 43}
  task_7: {agent: agent_2, tick: 94}
  task_8: {agent: agent_2, tick: 239}
  task_9: {agent: agent_8, tick: 355}
  task_10: {agent: agent_5, tick: 212}
  task_11: {agent: agent_8, tick: 46}
  task_12: {agent: agent_5, tick: 305}
  task_13: {agent: agent_1, tick: 297}
  task_14: {agent: agent_7, tick: 323}
  task_15: {agent: agent_7, tick: 200}
  task_16: {agent: agent_6, tick: 212}
  task_17: {agent: agent_0, tick: 304}
  task_18: {agent: agent_8, tick: 315}
  task_19: {agent: agent_6, tick: 357}
  task_20: {agent: agent_9, tick: 100}
  task_21: {agent: agent_3, tick: 307}
  task_22: {agent: agent_5, tick: 190}
  task_23: {agent: agent_6, tick: 80}
  task_24: {agent: agent_8, tick: 181}
  task_25: {agent: agent_7, tick: 352}
  task_26: {agent: agent_1, tick: 210}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_3, tick: 240}
  task_30: {agent: agent_9, tick: 350}
  task_31: {agent: agent_3, tick: 166}
  task_32: {agent: agent_9, tick: 321}
  task_33: {agent: agent_3, tick: 353}
  task_34: {agent: agent_6, tick: 188}
  task_35: {agent: agent_6, tick: 285}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_1, tick: 356}
  task_38: {agent: agent_2, tick: 346}
  task_39: {agent: agent_9, tick: 197}
  task_40: {agent: agent_0, tick: 359}
  task_41: {agent: agent_3, tick: 97}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_7, tick: 233}
  task_45: {agent: agent_5, tick: 353}
  task_46: {agent: agent_8, tick: 261}
  task_47: {agent: agent_0, tick: 191}
  task_48: {agent: agent_4, tick: 229}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.176492965
