mission: problem_1
approach: adaptive
seed: 112016
makespan_ticks: 451
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 204, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_6, tick: 346, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 53}
  task_1: {agent: agent_0, tick: 162}
  task_2: {agent: agent_9, tick: 258}
  task_3: {agent: agent_4, tick: 158}
  task_4: {agent: agent_5, tick: 151}
  task_5: {agent: agent_4, tick: 272}
  task_6: {agent: agent_2, tick: 43}
  task_7: {agent: agent_1, tick: 202}
  task_8: {agent: agent_5, tick: 111}
  task_9: {agent: agent_7, tick: 116}
  task_10: {agent: agent_5, tick: 450}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_6, tick: 69}
  task_13: {agent: agent_1, tick: 255}
  task_14: {agent: agent_3, tick: 167}
  task_15: {agent: agent_7, tick: 197}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_9, tick: 198}
  task_18: {agent: agent_7, tick: 76}
  task_19: {agent: agent_6, tick: 192}
  task_20: {agent: agent_9, tick: 357}
  task_21: {agent: agent_2, tick: 212}
  task_22: {agent: agent_3, tick: 138}
  task_23: {agent: agent_3, tick: 281}
  task_24: {agent: agent_6, tick: 121}
  task_25: {agent: agent_5, tick: 418}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_5, tick: 281}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_4, tick: 76}
  task_30: {agent: agent_9, tick: 274}
  task_31: {agent: agent_7, tick: 283}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_2, tick: 287}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 72}
  task_36: {agent: agent_3, tick: 218}
  task_37: {agent: agent_1, tick: 135}
  task_38: {agent: agent_0, tick: 133}
  task_39: {agent: agent_6, tick: 271}
  task_40: {agent: agent_9, tick: 114}
  task_41: {agent: agent_5, tick: 233}
  task_42: {agent: agent_2, tick: 148}
  task_43: {agent: agent_8, tick: 282}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 192}
  task_46: {agent: agent_8, tick: 114}
  task_47: {agent: agent_2, tick: 241}
  task_48: {agent: agent_4, tick: 233}
  task_49: {agent: agent_7, tick: 239}
wall_time_s: 0.094529752
