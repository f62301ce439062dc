mission: problem_1
approach: planner
seed: 113002
makespan_ticks: 530
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 93, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_0, tick: 195, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_2, tick: 309, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 517}
  task_1: {agent: agent_0, tick: 27}
  task_2: {agent: agent_9, tick: 126}
  task_3: {agent: agent_1, tick: 275}
  task_4: {agent: agent_4, tick: 38}
  task_5: {agent: agent_5, tick: 485}
  task_6: {agent: agent_5, tick: 93}
  task_7: {agent: agent_1, tick: 153}
  task_8: {agent: agent_2, tick: 248}
  task_9: {agent: agent_8, tick: 166}
  task_10: {agent: agent_6, tick: 340}
  task_11: {agent: agent_3, tick: 40}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_3, tick: 275}
  task_14: {agent: agent_7, tick: 497}
  task_15: {agent: agent_7, tick: 309}
  task_16: {agent: agent_6, tick: 275}
  task_17: {agent: agent_9, tick: 278}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_7, tick: 424}
  task_20: {agent: agent_0, tick: 270}
  task_21: {agent: agent_5, tick: 381}
  task_22: {agent: agent_6, tick: 400}
  task_23: {agent: agent_5, tick: 179}
  task_24: {agent: agent_8, tick: 278}
  task_25: {agent: agent_3, tick: 383}
  task_26: {agent: agent_1, tick: 459}
  task_27: {agent: agent_6, tick: 529}
  task_28: {agent: agent_1, tick: 362}
  task_29: {agent: agent_2, tick: 401}
  task_30: {agent: agent_2, tick: 143}
  task_31: {agent: agent_8, tick: 487}
  task_32: {agent: agent_9, tick: 187}
  task_33: {agent: agent_5, tick: 427}
  task_34: {agent: agent_6, tick: 474}
  task_35: {agent: agent_5, tick: 59}
  task_36: {agent: agent_4, tick: 399}
  task_37: {agent: agent_4, tick: 182}
  task_38: {agent: agent_0, tick: 162}
  task_39: {agent: agent_6, tick: 160}
  task_40: {agent: agent_9, tick: 373}
  task_41: {agent: agent_5, tick: 249}
  task_42: {agent: agent_6, tick: 42}
  task_43: {agent: agent_7, tick: 154}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 379}
  task_46: {agent: agent_3, tick: 142}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 90}
  task_49: {agent: agent_8, tick: 127}
wall_time_s: 0.332588416
