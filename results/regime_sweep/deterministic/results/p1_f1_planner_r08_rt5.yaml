mission: problem_1
approach: planner
seed: 111008
makespan_ticks: 402
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 109, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 362}
  task_1: {agent: agent_0, tick: 311}
  task_2: {agent: agent_0, tick: 274}
  task_3: {agent: agent_0, tick: 192}
  task_4: {agent: agent_5, tick: 40}
  task_5: {agent: agent_0, tick: 400}
  task_6: {agent: agent_2, tick: 266}
  task_7: {agent: agent_3, tick: 392}
  task_8: {agent: agent_6, tick: 398}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_3, tick: 69}
  task_11: {agent: agent_8, tick: 312}
  task_12: {agent: agent_6, tick: 227}
  task_13: {agent: agent_1, tick: 399}
  task_14: {agent: agent_8, tick: 395}
  task_15: {agent: agent_7, tick: 324}
  task_16: {agent: agent_3, tick: 166}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_5, tick: 247}
  task_19: {agent: agent_7, tick: 110}
  task_20: {agent: agent_9, tick: 258}
  task_21: {agent: agent_2, tick: 371}
  task_22: {agent: agent_3, tick: 254}
  task_23: {agent: agent_5, tick: 313}
  task_24: {agent: agent_3, tick: 329}
  task_25: {agent: agent_7, tick: 193}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_2, tick: 153}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_0, tick: 229}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_6, tick: 104}
  task_32: {agent: agent_9, tick: 385}
  task_33: {agent: agent_5, tick: 203}
  task_34: {agent: agent_2, tick: 88}
  task_35: {agent: agent_6, tick: 261}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_2, tick: 226}
  task_38: {agent: agent_1, tick: 293}
  task_39: {agent: agent_6, tick: 327}
  task_40: {agent: agent_9, tick: 141}
  task_41: {agent: agent_5, tick: 368}
  task_42: {agent: agent_9, tick: 309}
  task_43: {agent: agent_5, tick: 108}
  task_44: {agent: agent_7, tick: 357}
  task_45: {agent: agent_8, tick: 145}
  task_46: {agent: agent_8, tick: 209}
  task_47: {agent: agent_2, tick: 401}
  task_48: {agent: agent_1, tick: 229}
  task_49: {agent: agent_8, tick: 289}
wall_time_s: 0.181565978
