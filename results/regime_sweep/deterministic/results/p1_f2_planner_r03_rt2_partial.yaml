mission: problem_1
approach: planner
seed: 112003
makespan_ticks: 407
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 87, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_3, tick: 272, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 330}
  task_1: {agent: agent_5, tick: 24}
  task_2: {agent: agent_2, tick: 38}
  task_3: {agent: agent_4, tick: 365}
  task_4: {agent: agent_4, tick: 142}
  task_5: {agent: agent_4, tick: 260}
  task_6: {agent: agent_3, tick: 215}
  task_7: {agent: agent_0, tick: 187}
  task_8: {agent: agent_5, tick: 75}
  task_9: {agent: agent_8, tick: 148}
  task_10: {agent: agent_3, tick: 104}
  task_11: {agent: agent_8, tick: 188}
  task_12: {agent: agent_5, tick: 406}
  task_13: {agent: agent_3, tick: 70}
  task_14: {agent: agent_5, tick: 315}
  task_15: {agent: agent_8, tick: 279}
  task_16: {agent: agent_8, tick: 339}
  task_17: {agent: agent_9, tick: 372}
  task_18: {agent: agent_3, tick: 306}
  task_19: {agent: agent_7, tick: 278}
  task_20: {agent: agent_9, tick: 170}
  task_21: {agent: agent_5, tick: 176}
  task_22: {agent: agent_3, tick: 163}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_6, tick: 273}
  task_25: {agent: agent_7, tick: 358}
  task_26: {agent: agent_4, tick: 112}
  task_27: {agent: agent_2, tick: 251}
  task_28: {agent: agent_1, tick: 150}
  task_29: {agent: agent_4, tick: 196}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_6, tick: 89}
  task_32: {agent: agent_9, tick: 256}
  task_33: {agent: agent_6, tick: 405}
  task_34: {agent: agent_6, tick: 136}
  task_35: {agent: agent_5, tick: 253}
  task_36: {agent: agent_6, tick: 192}
  task_37: {agent: agent_0, tick: 241}
  task_38: {agent: agent_1, tick: 259}
  task_39: {agent: agent_0, tick: 333}
  task_40: {agent: agent_6, tick: 199}
  task_41: {agent: agent_2, tick: 295}
  task_42: {agent: agent_2, tick: 135}
  task_43: {agent: agent_7, tick: 189}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_3, tick: 397}
  task_46: {agent: agent_7, tick: 83}
  task_47: {agent: agent_6, tick: 360}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.465559093
