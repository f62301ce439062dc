mission: problem_1
approach: planner
seed: 112024
makespan_ticks: 463
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 83, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_5, tick: 248, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 180}
  task_1: {agent: agent_2, tick: 319}
  task_2: {agent: agent_0, tick: 160}
  task_3: {agent: agent_5, tick: 240}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_5, tick: 157}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_0, tick: 78}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 389}
  task_10: {agent: agent_3, tick: 78}
  task_11: {agent: agent_8, tick: 163}
  task_12: {agent: agent_2, tick: 246}
  task_13: {agent: agent_3, tick: 169}
  task_14: {agent: agent_6, tick: 216}
  task_15: {agent: agent_8, tick: 347}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_0, tick: 399}
  task_18: {agent: agent_8, tick: 436}
  task_19: {agent: agent_7, tick: 462}
  task_20: {agent: agent_9, tick: 344}
  task_21: {agent: agent_3, tick: 378}
  task_22: {agent: agent_6, tick: 186}
  task_23: {agent: agent_0, tick: 360}
  task_24: {agent: agent_7, tick: 176}
  task_25: {agent: agent_6, tick: 245}
  task_26: {agent: agent_1, tick: 436}
  task_27: {agent: agent_2, tick: 442}
  task_28: {agent: agent_0, tick: 460}
  task_29: {agent: agent_1, tick: 339}
  task_30: {agent: agent_2, tick: 349}
  task_31: {agent: agent_6, tick: 401}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_3, tick: 424}
  task_34: {agent: agent_6, tick: 353}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_2, tick: 158}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 237}
  task_39: {agent: agent_9, tick: 186}
  task_40: {agent: agent_2, tick: 75}
  task_41: {agent: agent_6, tick: 445}
  task_42: {agent: agent_9, tick: 395}
  task_43: {agent: agent_7, tick: 372}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 238}
  task_46: {agent: agent_3, tick: 459}
  task_47: {agent: agent_9, tick: 443}
  task_48: {agent: agent_0, tick: 237}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.352418491
