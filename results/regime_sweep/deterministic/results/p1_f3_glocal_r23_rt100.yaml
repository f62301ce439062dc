mission: problem_1
approach: glocal
seed: 113023
makespan_ticks: 484
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 196, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_3, tick: 274, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_7, tick: 382, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 3}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_3, tick: 248}
  task_1: {agent: agent_1, tick: 243}
  task_2: {agent: agent_0, tick: 175}
  task_3: {agent: agent_0, tick: 87}
  task_4: {agent: agent_6, tick: 176}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_2, tick: 94}
  task_7: {agent: agent_2, tick: 71}
  task_8: {agent: agent_2, tick: 193}
  task_9: {agent: agent_7, tick: 343}
  task_10: {agent: agent_5, tick: 214}
  task_11: {agent: agent_5, tick: 483}
  task_12: {agent: agent_2, tick: 307}
  task_13: {agent: agent_4, tick: 229}
  task_14: {agent: agent_5, tick: 303}
  task_15: {agent: agent_8, tick: 154}
  task_16: {agent: agent_5, tick: 135}
  task_17: {agent: agent_9, tick: 309}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_7, tick: 150}
  task_20: {agent: agent_9, tick: 148}
  task_21: {agent: agent_6, tick: 260}
  task_22: {agent: agent_5, tick: 274}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 79}
  task_25: {agent: agent_5, tick: 182}
  task_26: {agent: agent_0, tick: 246}
  task_27: {agent: agent_3, tick: 81}
  task_28: {agent: agent_1, tick: 104}
  task_29: {agent: agent_4, tick: 76}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_5, tick: 464}
  task_32: {agent: agent_0, tick: 151}
  task_33: {agent: agent_6, tick: 306}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 124}
  task_36: {agent: agent_4, tick: 273}
  task_37: {agent: agent_4, tick: 177}
  task_38: {agent: agent_1, tick: 214}
  task_39: {agent: agent_2, tick: 250}
  task_40: {agent: agent_0, tick: 305}
  task_41: {agent: agent_6, tick: 125}
  task_42: {agent: agent_9, tick: 199}
  task_43: {agent: agent_7, tick: 261}
  task_44: {agent: agent_7, tick: 310}
  task_45: {agent: agent_3, tick: 200}
  task_46: {agent: agent_6, tick: 341}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_1, tick: 306}
  task_49: {agent: agent_7, tick: 382}
wall_time_s: 0.092503812
