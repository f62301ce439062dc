mission: problem_1
approach: adaptive
seed: 112004
makespan_ticks: 422
tick_s: 1.0
failures:
  - {agent: agent_1, tick: 78, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_6, tick: 282, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 170}
  task_1: {agent: agent_6, tick: 68}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_4, tick: 291}
  task_4: {agent: agent_0, tick: 36}
  task_5: {agent: agent_4, tick: 208}
  task_6: {agent: agent_2, tick: 138}
  task_7: {agent: agent_0, tick: 118}
  task_8: {agent: agent_6, tick: 119}
  task_9: {agent: agent_8, tick: 179}
  task_10: {agent: agent_2, tick: 222}
  task_11: {agent: agent_3, tick: 110}
  task_12: {agent: agent_2, tick: 369}
  task_13: {agent: agent_0, tick: 171}
  task_14: {agent: agent_7, tick: 155}
  task_15: {agent: agent_8, tick: 138}
  task_16: {agent: agent_7, tick: 71}
  task_17: {agent: agent_9, tick: 271}
  task_18: {agent: agent_8, tick: 294}
  task_19: {agent: agent_7, tick: 376}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_3, tick: 217}
  task_22: {agent: agent_2, tick: 282}
  task_23: {agent: agent_5, tick: 208}
  task_24: {agent: agent_7, tick: 234}
  task_25: {agent: agent_7, tick: 119}
  task_26: {agent: agent_6, tick: 252}
  task_27: {agent: agent_5, tick: 296}
  task_28: {agent: agent_4, tick: 369}
  task_29: {agent: agent_3, tick: 296}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_5, tick: 246}
  task_32: {agent: agent_9, tick: 188}
  task_33: {agent: agent_3, tick: 263}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 167}
  task_36: {agent: agent_5, tick: 145}
  task_37: {agent: agent_0, tick: 230}
  task_38: {agent: agent_4, tick: 125}
  task_39: {agent: agent_2, tick: 421}
  task_40: {agent: agent_0, tick: 247}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_9, tick: 111}
  task_43: {agent: agent_5, tick: 86}
  task_44: {agent: agent_8, tick: 67}
  task_45: {agent: agent_7, tick: 296}
  task_46: {agent: agent_8, tick: 240}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_6, tick: 190}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.199742574
