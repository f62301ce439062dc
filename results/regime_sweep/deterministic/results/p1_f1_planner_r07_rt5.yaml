mission: problem_1
approach: planner
seed: 111007
makespan_ticks: 356
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 81, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 140}
  task_1: {agent: agent_4, tick: 309}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_1, tick: 146}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_0, tick: 111}
  task_6: {agent: agent_5, tick: 170}
  task_7: {agent: agent_1, tick: 251}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_6, tick: 241}
  task_10: {agent: agent_2, tick: 355}
  task_11: {agent: agent_7, tick: 275}
  task_12: {agent: agent_5, tick: 232}
  task_13: {agent: agent_1, tick: 352}
  task_14: {agent: agent_8, tick: 355}
  task_15: {agent: agent_3, tick: 220}
  task_16: {agent: agent_7, tick: 350}
  task_17: {agent: agent_2, tick: 208}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_8, tick: 153}
  task_20: {agent: agent_0, tick: 263}
  task_21: {agent: agent_6, tick: 161}
  task_22: {agent: agent_2, tick: 334}
  task_23: {agent: agent_2, tick: 169}
  task_24: {agent: agent_7, tick: 122}
  task_25: {agent: agent_8, tick: 318}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_3, tick: 272}
  task_29: {agent: agent_6, tick: 201}
  task_30: {agent: agent_0, tick: 348}
  task_31: {agent: agent_7, tick: 307}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 351}
  task_34: {agent: agent_3, tick: 107}
  task_35: {agent: agent_5, tick: 135}
  task_36: {agent: agent_1, tick: 304}
  task_37: {agent: agent_6, tick: 351}
  task_38: {agent: agent_4, tick: 279}
  task_39: {agent: agent_0, tick: 182}
  task_40: {agent: agent_6, tick: 302}
  task_41: {agent: agent_3, tick: 338}
  task_42: {agent: agent_0, tick: 313}
  task_43: {agent: agent_8, tick: 243}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 185}
  task_46: {agent: agent_5, tick: 302}
  task_47: {agent: agent_6, tick: 112}
  task_48: {agent: agent_4, tick: 215}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.171175682
