mission: problem_1
approach: planner
seed: 112020
makespan_ticks: 442
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 85, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_3, tick: 232, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 441}
  task_1: {agent: agent_1, tick: 133}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_1, tick: 372}
  task_4: {agent: agent_2, tick: 184}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_4, tick: 295}
  task_8: {agent: agent_6, tick: 168}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_5, tick: 189}
  task_11: {agent: agent_7, tick: 195}
  task_12: {agent: agent_6, tick: 216}
  task_13: {agent: agent_4, tick: 348}
  task_14: {agent: agent_5, tick: 316}
  task_15: {agent: agent_8, tick: 333}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_0, tick: 440}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_7, tick: 429}
  task_20: {agent: agent_0, tick: 309}
  task_21: {agent: agent_2, tick: 137}
  task_22: {agent: agent_5, tick: 286}
  task_23: {agent: agent_0, tick: 402}
  task_24: {agent: agent_7, tick: 357}
  task_25: {agent: agent_8, tick: 418}
  task_26: {agent: agent_4, tick: 145}
  task_27: {agent: agent_6, tick: 393}
  task_28: {agent: agent_5, tick: 409}
  task_29: {agent: agent_0, tick: 125}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_6, tick: 343}
  task_32: {agent: agent_0, tick: 84}
  task_33: {agent: agent_3, tick: 181}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 225}
  task_38: {agent: agent_1, tick: 196}
  task_39: {agent: agent_2, tick: 406}
  task_40: {agent: agent_2, tick: 226}
  task_41: {agent: agent_6, tick: 437}
  task_42: {agent: agent_2, tick: 338}
  task_43: {agent: agent_7, tick: 141}
  task_44: {agent: agent_7, tick: 275}
  task_45: {agent: agent_8, tick: 186}
  task_46: {agent: agent_8, tick: 108}
  task_47: {agent: agent_0, tick: 175}
  task_48: {agent: agent_1, tick: 293}
  task_49: {agent: agent_7, tick: 228}
wall_time_s: 0.50730443
