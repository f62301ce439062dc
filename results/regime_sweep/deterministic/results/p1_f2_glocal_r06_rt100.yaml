mission: problem_1
approach: glocal
seed: 112006
makespan_ticks: 400
tick_s: 1.0
failures:
  - {agent: agent_7, tick: 121, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_3, tick: 229, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 305}
  task_1: {agent: agent_0, tick: 140}
  task_2: {agent: agent_9, tick: 203}
  task_3: {agent: agent_4, tick: 121}
  task_4: {agent: agent_6, tick: 35}
  task_5: {agent: agent_0, tick: 107}
  task_6: {agent: agent_5, tick: 70}
  task_7: {agent: agent_6, tick: 117}
  task_8: {agent: agent_2, tick: 108}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_3, tick: 199}
  task_11: {agent: agent_8, tick: 163}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_1, tick: 297}
  task_14: {agent: agent_5, tick: 272}
  task_15: {agent: agent_8, tick: 289}
  task_16: {agent: agent_3, tick: 89}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_8, tick: 82}
  task_19: {agent: agent_8, tick: 395}
  task_20: {agent: agent_2, tick: 170}
  task_21: {agent: agent_2, tick: 249}
  task_22: {agent: agent_3, tick: 177}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_6, tick: 185}
  task_25: {agent: agent_5, tick: 301}
  task_26: {agent: agent_0, tick: 203}
  task_27: {agent: agent_5, tick: 399}
  task_28: {agent: agent_1, tick: 188}
  task_29: {agent: agent_1, tick: 111}
  task_30: {agent: agent_9, tick: 219}
  task_31: {agent: agent_3, tick: 46}
  task_32: {agent: agent_9, tick: 179}
  task_33: {agent: agent_2, tick: 295}
  task_34: {agent: agent_5, tick: 206}
  task_35: {agent: agent_6, tick: 147}
  task_36: {agent: agent_1, tick: 249}
  task_37: {agent: agent_0, tick: 282}
  task_38: {agent: agent_4, tick: 261}
  task_39: {agent: agent_9, tick: 296}
  task_40: {agent: agent_0, tick: 300}
  task_41: {agent: agent_5, tick: 164}
  task_42: {agent: agent_6, tick: 325}
  task_43: {agent: agent_6, tick: 256}
  task_44: {agent: agent_8, tick: 218}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_6, tick: 366}
  task_47: {agent: agent_0, tick: 64}
  task_48: {agent: agent_4, tick: 196}
  task_49: {agent: agent_8, tick: 140}
wall_time_s: 0.093762556
