mission: problem_1
approach: planner
seed: 112003
makespan_ticks: 430
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 87, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_3, tick: 275, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 332}
  task_1: {agent: agent_5, tick: 24}
  task_2: {agent: agent_2, tick: 38}
  task_3: {agent: agent_4, tick: 425}
  task_4: {agent: agent_4, tick: 178}
  task_5: {agent: agent_3, tick: 338}
  task_6: {agent: agent_3, tick: 218}
  task_7: {agent: agent_0, tick: 190}
  task_8: {agent: agent_5, tick: 75}
  task_9: {agent: agent_8, tick: 151}
  task_10: {agent: agent_3, tick: 107}
  task_11: {agent: agent_8, tick: 191}
  task_12: {agent: agent_5, tick: 414}
  task_13: {agent: agent_3, tick: 70}
  task_14: {agent: agent_6, tick: 387}
  task_15: {agent: agent_8, tick: 339}
  task_16: {agent: agent_8, tick: 400}
  task_17: {agent: agent_9, tick: 378}
  task_18: {agent: agent_3, tick: 404}
  task_19: {agent: agent_7, tick: 330}
  task_20: {agent: agent_9, tick: 173}
  task_21: {agent: agent_5, tick: 179}
  task_22: {agent: agent_3, tick: 166}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 388}
  task_25: {agent: agent_6, tick: 350}
  task_26: {agent: agent_4, tick: 147}
  task_27: {agent: agent_2, tick: 254}
  task_28: {agent: agent_1, tick: 153}
  task_29: {agent: agent_4, tick: 231}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_6, tick: 114}
  task_32: {agent: agent_9, tick: 259}
  task_33: {agent: agent_2, tick: 429}
  task_34: {agent: agent_6, tick: 162}
  task_35: {agent: agent_5, tick: 256}
  task_36: {agent: agent_6, tick: 217}
  task_37: {agent: agent_0, tick: 244}
  task_38: {agent: agent_1, tick: 262}
  task_39: {agent: agent_0, tick: 339}
  task_40: {agent: agent_6, tick: 225}
  task_41: {agent: agent_2, tick: 315}
  task_42: {agent: agent_2, tick: 138}
  task_43: {agent: agent_7, tick: 192}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 363}
  task_46: {agent: agent_7, tick: 83}
  task_47: {agent: agent_0, tick: 424}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.27791879
