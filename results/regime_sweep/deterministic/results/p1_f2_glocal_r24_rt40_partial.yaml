mission: problem_1
approach: glocal
seed: 112024
makespan_ticks: 322
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 83, repaired_by: agents, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_5, tick: 242, repaired_by: agents, cause: injected, kind: partial, capability: camera}
replans: {planner: 0, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 287}
  task_1: {agent: agent_0, tick: 131}
  task_2: {agent: agent_9, tick: 191}
  task_3: {agent: agent_4, tick: 277}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_1, tick: 235}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_0, tick: 78}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_3, tick: 216}
  task_10: {agent: agent_3, tick: 78}
  task_11: {agent: agent_3, tick: 165}
  task_12: {agent: agent_6, tick: 273}
  task_13: {agent: agent_6, tick: 125}
  task_14: {agent: agent_8, tick: 282}
  task_15: {agent: agent_8, tick: 104}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_2, tick: 277}
  task_18: {agent: agent_3, tick: 289}
  task_19: {agent: agent_7, tick: 140}
  task_20: {agent: agent_9, tick: 151}
  task_21: {agent: agent_5, tick: 141}
  task_22: {agent: agent_6, tick: 186}
  task_23: {agent: agent_2, tick: 293}
  task_24: {agent: agent_7, tick: 198}
  task_25: {agent: agent_8, tick: 245}
  task_26: {agent: agent_1, tick: 133}
  task_27: {agent: agent_2, tick: 182}
  task_28: {agent: agent_4, tick: 174}
  task_29: {agent: agent_5, tick: 247}
  task_30: {agent: agent_9, tick: 207}
  task_31: {agent: agent_8, tick: 165}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 214}
  task_34: {agent: agent_2, tick: 127}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_4, tick: 104}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_0, tick: 234}
  task_39: {agent: agent_9, tick: 284}
  task_40: {agent: agent_2, tick: 75}
  task_41: {agent: agent_2, tick: 226}
  task_42: {agent: agent_0, tick: 175}
  task_43: {agent: agent_7, tick: 268}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_6, tick: 321}
  task_46: {agent: agent_5, tick: 165}
  task_47: {agent: agent_0, tick: 286}
  task_48: {agent: agent_1, tick: 196}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.101161433
