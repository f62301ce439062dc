mission: problem_1
approach: glocal
seed: 111025
makespan_ticks: 354
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 181, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 179}
  task_1: {agent: agent_0, tick: 116}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_2, tick: 95}
  task_4: {agent: agent_4, tick: 38}
  task_5: {agent: agent_4, tick: 265}
  task_6: {agent: agent_3, tick: 103}
  task_7: {agent: agent_1, tick: 175}
  task_8: {agent: agent_6, tick: 64}
  task_9: {agent: agent_8, tick: 99}
  task_10: {agent: agent_5, tick: 353}
  task_11: {agent: agent_7, tick: 249}
  task_12: {agent: agent_6, tick: 113}
  task_13: {agent: agent_0, tick: 272}
  task_14: {agent: agent_3, tick: 288}
  task_15: {agent: agent_8, tick: 180}
  task_16: {agent: agent_5, tick: 274}
  task_17: {agent: agent_9, tick: 139}
  task_18: {agent: agent_8, tick: 241}
  task_19: {agent: agent_7, tick: 158}
  task_20: {agent: agent_6, tick: 186}
  task_21: {agent: agent_6, tick: 265}
  task_22: {agent: agent_3, tick: 258}
  task_23: {agent: agent_1, tick: 291}
  task_24: {agent: agent_3, tick: 171}
  task_25: {agent: agent_5, tick: 321}
  task_26: {agent: agent_0, tick: 94}
  task_27: {agent: agent_5, tick: 174}
  task_28: {agent: agent_1, tick: 251}
  task_29: {agent: agent_2, tick: 180}
  task_30: {agent: agent_0, tick: 194}
  task_31: {agent: agent_7, tick: 281}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_2, tick: 147}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_3, tick: 133}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_1, tick: 107}
  task_38: {agent: agent_4, tick: 235}
  task_39: {agent: agent_9, tick: 270}
  task_40: {agent: agent_0, tick: 295}
  task_41: {agent: agent_5, tick: 233}
  task_42: {agent: agent_0, tick: 159}
  task_43: {agent: agent_5, tick: 86}
  task_44: {agent: agent_8, tick: 67}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_8, tick: 284}
  task_47: {agent: agent_6, tick: 295}
  task_48: {agent: agent_4, tick: 125}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.122168015
