mission: problem_1
approach: adaptive
seed: 113002
makespan_ticks: 488
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 93, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_0, tick: 187, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_2, tick: 348, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_3, tick: 294}
  task_1: {agent: agent_0, tick: 27}
  task_2: {agent: agent_9, tick: 118}
  task_3: {agent: agent_1, tick: 347}
  task_4: {agent: agent_4, tick: 38}
  task_5: {agent: agent_3, tick: 332}
  task_6: {agent: agent_5, tick: 93}
  task_7: {agent: agent_1, tick: 104}
  task_8: {agent: agent_6, tick: 272}
  task_9: {agent: agent_8, tick: 158}
  task_10: {agent: agent_5, tick: 328}
  task_11: {agent: agent_3, tick: 40}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_4, tick: 237}
  task_14: {agent: agent_7, tick: 365}
  task_15: {agent: agent_8, tick: 239}
  task_16: {agent: agent_7, tick: 164}
  task_17: {agent: agent_9, tick: 262}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_8, tick: 346}
  task_20: {agent: agent_9, tick: 487}
  task_21: {agent: agent_6, tick: 351}
  task_22: {agent: agent_5, tick: 388}
  task_23: {agent: agent_5, tick: 171}
  task_24: {agent: agent_7, tick: 258}
  task_25: {agent: agent_7, tick: 329}
  task_26: {agent: agent_1, tick: 266}
  task_27: {agent: agent_5, tick: 485}
  task_28: {agent: agent_2, tick: 275}
  task_29: {agent: agent_6, tick: 430}
  task_30: {agent: agent_2, tick: 135}
  task_31: {agent: agent_5, tick: 209}
  task_32: {agent: agent_9, tick: 179}
  task_33: {agent: agent_6, tick: 398}
  task_34: {agent: agent_5, tick: 256}
  task_35: {agent: agent_5, tick: 59}
  task_36: {agent: agent_4, tick: 281}
  task_37: {agent: agent_4, tick: 174}
  task_38: {agent: agent_0, tick: 154}
  task_39: {agent: agent_6, tick: 152}
  task_40: {agent: agent_0, tick: 264}
  task_41: {agent: agent_2, tick: 341}
  task_42: {agent: agent_6, tick: 42}
  task_43: {agent: agent_7, tick: 105}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_3, tick: 246}
  task_46: {agent: agent_3, tick: 134}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 90}
  task_49: {agent: agent_8, tick: 119}
wall_time_s: 0.351733376
