mission: problem_1
approach: glocal
seed: 112008
makespan_ticks: 469
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 177, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_2, tick: 334, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 290}
  task_1: {agent: agent_4, tick: 281}
  task_2: {agent: agent_2, tick: 182}
  task_3: {agent: agent_1, tick: 170}
  task_4: {agent: agent_2, tick: 197}
  task_5: {agent: agent_3, tick: 253}
  task_6: {agent: agent_5, tick: 142}
  task_7: {agent: agent_6, tick: 147}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 138}
  task_10: {agent: agent_5, tick: 287}
  task_11: {agent: agent_3, tick: 110}
  task_12: {agent: agent_6, tick: 69}
  task_13: {agent: agent_5, tick: 195}
  task_14: {agent: agent_5, tick: 226}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_8, tick: 264}
  task_17: {agent: agent_0, tick: 265}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_7, tick: 268}
  task_20: {agent: agent_9, tick: 288}
  task_21: {agent: agent_2, tick: 138}
  task_22: {agent: agent_6, tick: 255}
  task_23: {agent: agent_0, tick: 282}
  task_24: {agent: agent_7, tick: 197}
  task_25: {agent: agent_5, tick: 256}
  task_26: {agent: agent_4, tick: 198}
  task_27: {agent: agent_3, tick: 81}
  task_28: {agent: agent_0, tick: 73}
  task_29: {agent: agent_1, tick: 88}
  task_30: {agent: agent_0, tick: 176}
  task_31: {agent: agent_8, tick: 221}
  task_32: {agent: agent_0, tick: 147}
  task_33: {agent: agent_6, tick: 468}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 108}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_4, tick: 101}
  task_38: {agent: agent_1, tick: 245}
  task_39: {agent: agent_9, tick: 143}
  task_40: {agent: agent_6, tick: 177}
  task_41: {agent: agent_2, tick: 278}
  task_42: {agent: agent_9, tick: 216}
  task_43: {agent: agent_7, tick: 141}
  task_44: {agent: agent_8, tick: 105}
  task_45: {agent: agent_5, tick: 58}
  task_46: {agent: agent_3, tick: 212}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 261}
  task_49: {agent: agent_8, tick: 177}
wall_time_s: 0.311284544
