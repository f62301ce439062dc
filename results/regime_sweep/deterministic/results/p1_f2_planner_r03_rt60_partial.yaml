mission: problem_1
approach: planner
seed: 112003
makespan_ticks: 540
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 87, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_3, tick: 330, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 442}
  task_1: {agent: agent_5, tick: 24}
  task_2: {agent: agent_2, tick: 38}
  task_3: {agent: agent_4, tick: 535}
  task_4: {agent: agent_4, tick: 233}
  task_5: {agent: agent_3, tick: 448}
  task_6: {agent: agent_3, tick: 273}
  task_7: {agent: agent_0, tick: 245}
  task_8: {agent: agent_5, tick: 75}
  task_9: {agent: agent_8, tick: 206}
  task_10: {agent: agent_3, tick: 162}
  task_11: {agent: agent_8, tick: 246}
  task_12: {agent: agent_5, tick: 524}
  task_13: {agent: agent_3, tick: 70}
  task_14: {agent: agent_6, tick: 497}
  task_15: {agent: agent_8, tick: 449}
  task_16: {agent: agent_8, tick: 510}
  task_17: {agent: agent_9, tick: 488}
  task_18: {agent: agent_3, tick: 514}
  task_19: {agent: agent_7, tick: 440}
  task_20: {agent: agent_9, tick: 228}
  task_21: {agent: agent_5, tick: 234}
  task_22: {agent: agent_3, tick: 221}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 498}
  task_25: {agent: agent_6, tick: 460}
  task_26: {agent: agent_4, tick: 202}
  task_27: {agent: agent_2, tick: 309}
  task_28: {agent: agent_1, tick: 208}
  task_29: {agent: agent_4, tick: 286}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_6, tick: 169}
  task_32: {agent: agent_9, tick: 314}
  task_33: {agent: agent_2, tick: 539}
  task_34: {agent: agent_6, tick: 217}
  task_35: {agent: agent_5, tick: 311}
  task_36: {agent: agent_6, tick: 272}
  task_37: {agent: agent_0, tick: 299}
  task_38: {agent: agent_1, tick: 317}
  task_39: {agent: agent_0, tick: 449}
  task_40: {agent: agent_6, tick: 280}
  task_41: {agent: agent_2, tick: 425}
  task_42: {agent: agent_2, tick: 193}
  task_43: {agent: agent_7, tick: 247}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 473}
  task_46: {agent: agent_7, tick: 83}
  task_47: {agent: agent_0, tick: 534}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.296059694
