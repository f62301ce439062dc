mission: problem_1
approach: planner
seed: 111028
makespan_ticks: 338
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 71, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 53}
  task_1: {agent: agent_6, tick: 165}
  task_2: {agent: agent_2, tick: 189}
  task_3: {agent: agent_4, tick: 154}
  task_4: {agent: agent_2, tick: 203}
  task_5: {agent: agent_4, tick: 323}
  task_6: {agent: agent_5, tick: 253}
  task_7: {agent: agent_6, tick: 255}
  task_8: {agent: agent_5, tick: 175}
  task_9: {agent: agent_7, tick: 114}
  task_10: {agent: agent_5, tick: 333}
  task_11: {agent: agent_8, tick: 269}
  task_12: {agent: agent_2, tick: 278}
  task_13: {agent: agent_1, tick: 337}
  task_14: {agent: agent_5, tick: 306}
  task_15: {agent: agent_8, tick: 190}
  task_16: {agent: agent_8, tick: 319}
  task_17: {agent: agent_9, tick: 158}
  task_18: {agent: agent_7, tick: 161}
  task_19: {agent: agent_7, tick: 332}
  task_20: {agent: agent_9, tick: 330}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_6, tick: 334}
  task_23: {agent: agent_1, tick: 116}
  task_24: {agent: agent_7, tick: 260}
  task_25: {agent: agent_3, tick: 230}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 328}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_1, tick: 184}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_8, tick: 250}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_2, tick: 101}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 219}
  task_36: {agent: agent_3, tick: 182}
  task_37: {agent: agent_1, tick: 285}
  task_38: {agent: agent_4, tick: 293}
  task_39: {agent: agent_2, tick: 329}
  task_40: {agent: agent_9, tick: 213}
  task_41: {agent: agent_3, tick: 117}
  task_42: {agent: agent_6, tick: 143}
  task_43: {agent: agent_8, tick: 112}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 116}
  task_46: {agent: agent_6, tick: 84}
  task_47: {agent: agent_2, tick: 138}
  task_48: {agent: agent_4, tick: 229}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.537821271
