mission: problem_1
approach: planner
seed: 113015
makespan_ticks: 630
tick_s: 1.0
failures:
  - {agent: agent_7, tick: 148, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 339, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 465, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 340}
  task_1: {agent: agent_1, tick: 290}
  task_2: {agent: agent_9, tick: 220}
  task_3: {agent: agent_4, tick: 612}
  task_4: {agent: agent_1, tick: 244}
  task_5: {agent: agent_0, tick: 290}
  task_6: {agent: agent_5, tick: 629}
  task_7: {agent: agent_4, tick: 275}
  task_8: {agent: agent_6, tick: 251}
  task_9: {agent: agent_8, tick: 62}
  task_10: {agent: agent_2, tick: 120}
  task_11: {agent: agent_3, tick: 232}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_2, tick: 446}
  task_14: {agent: agent_8, tick: 590}
  task_15: {agent: agent_3, tick: 584}
  task_16: {agent: agent_3, tick: 335}
  task_17: {agent: agent_0, tick: 97}
  task_18: {agent: agent_5, tick: 238}
  task_19: {agent: agent_5, tick: 575}
  task_20: {agent: agent_2, tick: 621}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_2, tick: 257}
  task_23: {agent: agent_3, tick: 128}
  task_24: {agent: agent_8, tick: 315}
  task_25: {agent: agent_8, tick: 554}
  task_26: {agent: agent_1, tick: 126}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 121}
  task_29: {agent: agent_0, tick: 226}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_3, tick: 264}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 135}
  task_34: {agent: agent_3, tick: 311}
  task_35: {agent: agent_6, tick: 295}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_2, tick: 328}
  task_38: {agent: agent_0, tick: 588}
  task_39: {agent: agent_9, tick: 303}
  task_40: {agent: agent_9, tick: 465}
  task_41: {agent: agent_3, tick: 97}
  task_42: {agent: agent_0, tick: 336}
  task_43: {agent: agent_8, tick: 259}
  task_44: {agent: agent_5, tick: 281}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_5, tick: 87}
  task_47: {agent: agent_9, tick: 112}
  task_48: {agent: agent_6, tick: 107}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.358687314
