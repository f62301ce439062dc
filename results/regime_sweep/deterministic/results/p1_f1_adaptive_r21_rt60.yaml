mission: problem_1
approach: adaptive
seed: 111021
makespan_ticks: 397
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 212, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 273}
  task_1: {agent: agent_0, tick: 276}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_0, tick: 181}
  task_4: {agent: agent_0, tick: 26}
  task_5: {agent: agent_4, tick: 172}
  task_6: {agent: agent_2, tick: 157}
  task_7: {agent: agent_1, tick: 175}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_6, tick: 190}
  task_10: {agent: agent_3, tick: 276}
  task_11: {agent: agent_6, tick: 230}
  task_12: {agent: agent_2, tick: 107}
  task_13: {agent: agent_5, tick: 188}
  task_14: {agent: agent_3, tick: 215}
  task_15: {agent: agent_8, tick: 262}
  task_16: {agent: agent_5, tick: 226}
  task_17: {agent: agent_6, tick: 277}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_7, tick: 150}
  task_20: {agent: agent_0, tick: 342}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_5, tick: 145}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_7, tick: 79}
  task_25: {agent: agent_3, tick: 244}
  task_26: {agent: agent_1, tick: 266}
  task_27: {agent: agent_2, tick: 259}
  task_28: {agent: agent_0, tick: 79}
  task_29: {agent: agent_4, tick: 108}
  task_30: {agent: agent_9, tick: 95}
  task_31: {agent: agent_3, tick: 86}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 134}
  task_34: {agent: agent_5, tick: 263}
  task_35: {agent: agent_5, tick: 59}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_1, tick: 107}
  task_38: {agent: agent_4, tick: 228}
  task_39: {agent: agent_0, tick: 396}
  task_40: {agent: agent_2, tick: 188}
  task_41: {agent: agent_3, tick: 55}
  task_42: {agent: agent_9, tick: 155}
  task_43: {agent: agent_8, tick: 184}
  task_44: {agent: agent_8, tick: 105}
  task_45: {agent: agent_7, tick: 210}
  task_46: {agent: agent_7, tick: 274}
  task_47: {agent: agent_6, tick: 89}
  task_48: {agent: agent_0, tick: 256}
  task_49: {agent: agent_3, tick: 129}
wall_time_s: 0.120273154
