mission: problem_1
approach: planner
seed: 113027
makespan_ticks: 538
tick_s: 1.0
failures:
  - {agent: agent_7, tick: 129, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 312, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_4, tick: 386, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 127}
  task_1: {agent: agent_0, tick: 374}
  task_2: {agent: agent_9, tick: 229}
  task_3: {agent: agent_5, tick: 523}
  task_4: {agent: agent_0, tick: 26}
  task_5: {agent: agent_0, tick: 529}
  task_6: {agent: agent_3, tick: 279}
  task_7: {agent: agent_3, tick: 255}
  task_8: {agent: agent_2, tick: 288}
  task_9: {agent: agent_6, tick: 107}
  task_10: {agent: agent_3, tick: 129}
  task_11: {agent: agent_6, tick: 240}
  task_12: {agent: agent_2, tick: 231}
  task_13: {agent: agent_1, tick: 456}
  task_14: {agent: agent_8, tick: 87}
  task_15: {agent: agent_3, tick: 485}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_6, tick: 219}
  task_18: {agent: agent_5, tick: 269}
  task_19: {agent: agent_8, tick: 310}
  task_20: {agent: agent_9, tick: 482}
  task_21: {agent: agent_5, tick: 222}
  task_22: {agent: agent_2, tick: 98}
  task_23: {agent: agent_0, tick: 118}
  task_24: {agent: agent_8, tick: 462}
  task_25: {agent: agent_3, tick: 97}
  task_26: {agent: agent_0, tick: 295}
  task_27: {agent: agent_6, tick: 465}
  task_28: {agent: agent_0, tick: 79}
  task_29: {agent: agent_4, tick: 252}
  task_30: {agent: agent_0, tick: 226}
  task_31: {agent: agent_7, tick: 113}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 87}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_3, tick: 308}
  task_36: {agent: agent_6, tick: 522}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 225}
  task_39: {agent: agent_9, tick: 537}
  task_40: {agent: agent_6, tick: 530}
  task_41: {agent: agent_6, tick: 294}
  task_42: {agent: agent_9, tick: 290}
  task_43: {agent: agent_8, tick: 533}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 231}
  task_46: {agent: agent_5, tick: 39}
  task_47: {agent: agent_6, tick: 45}
  task_48: {agent: agent_0, tick: 490}
  task_49: {agent: agent_7, tick: 68}
wall_time_s: 0.489176776
