mission: problem_1
approach: glocal
seed: 113026
makespan_ticks: 521
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 213, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_6, tick: 303, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_2, tick: 418, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 3}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 77}
  task_1: {agent: agent_0, tick: 27}
  task_2: {agent: agent_6, tick: 161}
  task_3: {agent: agent_1, tick: 245}
  task_4: {agent: agent_6, tick: 176}
  task_5: {agent: agent_0, tick: 212}
  task_6: {agent: agent_2, tick: 204}
  task_7: {agent: agent_4, tick: 171}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_5, tick: 131}
  task_10: {agent: agent_3, tick: 91}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_2, tick: 266}
  task_13: {agent: agent_4, tick: 98}
  task_14: {agent: agent_7, tick: 299}
  task_15: {agent: agent_8, tick: 300}
  task_16: {agent: agent_8, tick: 146}
  task_17: {agent: agent_9, tick: 139}
  task_18: {agent: agent_5, tick: 178}
  task_19: {agent: agent_7, tick: 226}
  task_20: {agent: agent_2, tick: 339}
  task_21: {agent: agent_5, tick: 283}
  task_22: {agent: agent_3, tick: 151}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_3, tick: 225}
  task_25: {agent: agent_3, tick: 60}
  task_26: {agent: agent_1, tick: 164}
  task_27: {agent: agent_3, tick: 520}
  task_28: {agent: agent_4, tick: 248}
  task_29: {agent: agent_1, tick: 283}
  task_30: {agent: agent_2, tick: 375}
  task_31: {agent: agent_8, tick: 102}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 225}
  task_34: {agent: agent_2, tick: 88}
  task_35: {agent: agent_3, tick: 245}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_2, tick: 165}
  task_38: {agent: agent_0, tick: 134}
  task_39: {agent: agent_9, tick: 295}
  task_40: {agent: agent_9, tick: 193}
  task_41: {agent: agent_6, tick: 258}
  task_42: {agent: agent_0, tick: 179}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_8, tick: 229}
  task_45: {agent: agent_7, tick: 147}
  task_46: {agent: agent_5, tick: 308}
  task_47: {agent: agent_6, tick: 45}
  task_48: {agent: agent_6, tick: 131}
  task_49: {agent: agent_8, tick: 58}
wall_time_s: 0.106014299
