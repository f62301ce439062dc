mission: problem_1
approach: planner
seed: 111019
makespan_ticks: 393
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 152, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 266}
  task_1: {agent: agent_1, tick: 147}
  task_2: {agent: agent_0, tick: 391}
  task_3: {agent: agent_3, tick: 373}
  task_4: {agent: agent_4, tick: 124}
  task_5: {agent: agent_1, tick: 304}
  task_6: {agent: agent_2, tick: 43}
  task_7: {agent: agent_2, tick: 325}
  task_8: {agent: agent_6, tick: 64}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_2, tick: 143}
  task_11: {agent: agent_7, tick: 47}
  task_12: {agent: agent_2, tick: 387}
  task_13: {agent: agent_5, tick: 99}
  task_14: {agent: agent_5, tick: 130}
  task_15: {agent: agent_8, tick: 323}
  task_16: {agent: agent_7, tick: 122}
  task_17: {agent: agent_0, tick: 331}
  task_18: {agent: agent_8, tick: 150}
  task_19: {agent: agent_7, tick: 345}
  task_20: {agent: agent_0, tick: 74}
  task_21: {agent: agent_5, tick: 376}
  task_22: {agent: agent_2, tick: 122}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_7, tick: 274}
  task_25: {agent: agent_5, tick: 225}
  task_26: {agent: agent_1, tick: 126}
  task_27: {agent: agent_6, tick: 366}
  task_28: {agent: agent_4, tick: 102}
  task_29: {agent: agent_3, tick: 244}
  task_30: {agent: agent_9, tick: 388}
  task_31: {agent: agent_7, tick: 79}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_3, tick: 292}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 265}
  task_36: {agent: agent_4, tick: 298}
  task_37: {agent: agent_4, tick: 349}
  task_38: {agent: agent_0, tick: 138}
  task_39: {agent: agent_9, tick: 280}
  task_40: {agent: agent_2, tick: 250}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_9, tick: 353}
  task_43: {agent: agent_8, tick: 392}
  task_44: {agent: agent_8, tick: 252}
  task_45: {agent: agent_6, tick: 111}
  task_46: {agent: agent_8, tick: 96}
  task_47: {agent: agent_9, tick: 112}
  task_48: {agent: agent_1, tick: 378}
  task_49: {agent: agent_3, tick: 133}
wall_time_s: 0.171205907
