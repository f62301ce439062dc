mission: problem_1
approach: planner
seed: 113027
makespan_ticks: 598
tick_s: 1.0
failures:
  - {agent: agent_7, tick: 129, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 332, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_4, tick: 426, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 127}
  task_1: {agent: agent_0, tick: 414}
  task_2: {agent: agent_9, tick: 249}
  task_3: {agent: agent_5, tick: 583}
  task_4: {agent: agent_0, tick: 26}
  task_5: {agent: agent_0, tick: 589}
  task_6: {agent: agent_3, tick: 299}
  task_7: {agent: agent_3, tick: 275}
  task_8: {agent: agent_2, tick: 308}
  task_9: {agent: agent_6, tick: 107}
  task_10: {agent: agent_3, tick: 129}
  task_11: {agent: agent_6, tick: 260}
  task_12: {agent: agent_2, tick: 251}
  task_13: {agent: agent_1, tick: 516}
  task_14: {agent: agent_8, tick: 87}
  task_15: {agent: agent_3, tick: 545}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_6, tick: 239}
  task_18: {agent: agent_5, tick: 289}
  task_19: {agent: agent_8, tick: 330}
  task_20: {agent: agent_9, tick: 542}
  task_21: {agent: agent_5, tick: 242}
  task_22: {agent: agent_2, tick: 98}
  task_23: {agent: agent_0, tick: 118}
  task_24: {agent: agent_8, tick: 522}
  task_25: {agent: agent_3, tick: 97}
  task_26: {agent: agent_0, tick: 315}
  task_27: {agent: agent_6, tick: 525}
  task_28: {agent: agent_0, tick: 79}
  task_29: {agent: agent_4, tick: 272}
  task_30: {agent: agent_0, tick: 246}
  task_31: {agent: agent_7, tick: 113}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 87}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_3, tick: 328}
  task_36: {agent: agent_6, tick: 582}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 245}
  task_39: {agent: agent_9, tick: 597}
  task_40: {agent: agent_6, tick: 590}
  task_41: {agent: agent_6, tick: 314}
  task_42: {agent: agent_9, tick: 310}
  task_43: {agent: agent_8, tick: 593}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 251}
  task_46: {agent: agent_5, tick: 39}
  task_47: {agent: agent_6, tick: 45}
  task_48: {agent: agent_0, tick: 550}
  task_49: {agent: agent_7, tick: 68}
wall_time_s: 0.427106427
