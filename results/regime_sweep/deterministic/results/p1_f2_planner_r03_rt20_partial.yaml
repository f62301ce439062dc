mission: problem_1
approach: planner
seed: 112003
makespan_ticks: 460
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 87, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_3, tick: 290, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 362}
  task_1: {agent: agent_5, tick: 24}
  task_2: {agent: agent_2, tick: 38}
  task_3: {agent: agent_4, tick: 455}
  task_4: {agent: agent_4, tick: 193}
  task_5: {agent: agent_3, tick: 368}
  task_6: {agent: agent_3, tick: 233}
  task_7: {agent: agent_0, tick: 205}
  task_8: {agent: agent_5, tick: 75}
  task_9: {agent: agent_8, tick: 166}
  task_10: {agent: agent_3, tick: 122}
  task_11: {agent: agent_8, tick: 206}
  task_12: {agent: agent_5, tick: 444}
  task_13: {agent: agent_3, tick: 70}
  task_14: {agent: agent_6, tick: 417}
  task_15: {agent: agent_8, tick: 369}
  task_16: {agent: agent_8, tick: 430}
  task_17: {agent: agent_9, tick: 408}
  task_18: {agent: agent_3, tick: 434}
  task_19: {agent: agent_7, tick: 360}
  task_20: {agent: agent_9, tick: 188}
  task_21: {agent: agent_5, tick: 194}
  task_22: {agent: agent_3, tick: 181}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 418}
  task_25: {agent: agent_6, tick: 380}
  task_26: {agent: agent_4, tick: 162}
  task_27: {agent: agent_2, tick: 269}
  task_28: {agent: agent_1, tick: 168}
  task_29: {agent: agent_4, tick: 246}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_6, tick: 129}
  task_32: {agent: agent_9, tick: 274}
  task_33: {agent: agent_2, tick: 459}
  task_34: {agent: agent_6, tick: 177}
  task_35: {agent: agent_5, tick: 271}
  task_36: {agent: agent_6, tick: 232}
  task_37: {agent: agent_0, tick: 259}
  task_38: {agent: agent_1, tick: 277}
  task_39: {agent: agent_0, tick: 369}
  task_40: {agent: agent_6, tick: 240}
  task_41: {agent: agent_2, tick: 345}
  task_42: {agent: agent_2, tick: 153}
  task_43: {agent: agent_7, tick: 207}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 393}
  task_46: {agent: agent_7, tick: 83}
  task_47: {agent: agent_0, tick: 454}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.918560269
