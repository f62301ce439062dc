mission: problem_1
approach: adaptive
seed: 112027
makespan_ticks: 362
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 96, repaired_by: agents, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_5, tick: 231, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 162}
  task_1: {agent: agent_4, tick: 184}
  task_2: {agent: agent_9, tick: 275}
  task_3: {agent: agent_1, tick: 165}
  task_4: {agent: agent_3, tick: 216}
  task_5: {agent: agent_4, tick: 225}
  task_6: {agent: agent_6, tick: 142}
  task_7: {agent: agent_4, tick: 131}
  task_8: {agent: agent_6, tick: 64}
  task_9: {agent: agent_7, tick: 59}
  task_10: {agent: agent_5, tick: 153}
  task_11: {agent: agent_3, tick: 93}
  task_12: {agent: agent_3, tick: 291}
  task_13: {agent: agent_2, tick: 299}
  task_14: {agent: agent_5, tick: 189}
  task_15: {agent: agent_3, tick: 208}
  task_16: {agent: agent_8, tick: 285}
  task_17: {agent: agent_9, tick: 215}
  task_18: {agent: agent_8, tick: 128}
  task_19: {agent: agent_7, tick: 233}
  task_20: {agent: agent_0, tick: 229}
  task_21: {agent: agent_2, tick: 86}
  task_22: {agent: agent_2, tick: 361}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 291}
  task_25: {agent: agent_5, tick: 266}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_6, tick: 234}
  task_28: {agent: agent_1, tick: 279}
  task_29: {agent: agent_1, tick: 202}
  task_30: {agent: agent_9, tick: 291}
  task_31: {agent: agent_3, tick: 75}
  task_32: {agent: agent_9, tick: 132}
  task_33: {agent: agent_2, tick: 133}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 108}
  task_36: {agent: agent_2, tick: 244}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_4, tick: 280}
  task_39: {agent: agent_0, tick: 283}
  task_40: {agent: agent_2, tick: 252}
  task_41: {agent: agent_6, tick: 278}
  task_42: {agent: agent_0, tick: 111}
  task_43: {agent: agent_8, tick: 226}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 154}
  task_46: {agent: agent_8, tick: 73}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_3, tick: 127}
wall_time_s: 0.097669692
