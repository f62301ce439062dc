mission: problem_1
approach: adaptive
seed: 111024
makespan_ticks: 325
tick_s: 1.0
failures:
  - {agent: agent_1, tick: 104, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 62}
  task_1: {agent: agent_0, tick: 148}
  task_2: {agent: agent_6, tick: 164}
  task_3: {agent: agent_5, tick: 76}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_4, tick: 263}
  task_6: {agent: agent_3, tick: 256}
  task_7: {agent: agent_3, tick: 233}
  task_8: {agent: agent_2, tick: 88}
  task_9: {agent: agent_6, tick: 129}
  task_10: {agent: agent_2, tick: 299}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_2, tick: 137}
  task_13: {agent: agent_2, tick: 216}
  task_14: {agent: agent_7, tick: 239}
  task_15: {agent: agent_7, tick: 127}
  task_16: {agent: agent_7, tick: 188}
  task_17: {agent: agent_0, tick: 256}
  task_18: {agent: agent_5, tick: 246}
  task_19: {agent: agent_8, tick: 269}
  task_20: {agent: agent_9, tick: 148}
  task_21: {agent: agent_5, tick: 129}
  task_22: {agent: agent_2, tick: 277}
  task_23: {agent: agent_0, tick: 272}
  task_24: {agent: agent_3, tick: 324}
  task_25: {agent: agent_7, tick: 268}
  task_26: {agent: agent_4, tick: 161}
  task_27: {agent: agent_3, tick: 131}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_5, tick: 267}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_6, tick: 300}
  task_32: {agent: agent_6, tick: 69}
  task_33: {agent: agent_5, tick: 202}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_3, tick: 286}
  task_36: {agent: agent_6, tick: 241}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_0, tick: 119}
  task_39: {agent: agent_9, tick: 267}
  task_40: {agent: agent_6, tick: 213}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_9, tick: 199}
  task_43: {agent: agent_8, tick: 120}
  task_44: {agent: agent_6, tick: 96}
  task_45: {agent: agent_8, tick: 190}
  task_46: {agent: agent_5, tick: 154}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 224}
  task_49: {agent: agent_7, tick: 46}
wall_time_s: 0.090682044
