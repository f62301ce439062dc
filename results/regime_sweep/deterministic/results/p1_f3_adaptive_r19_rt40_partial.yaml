mission: problem_1
approach: adaptive
seed: 113019
makespan_ticks: 481
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 116, repaired_by: agents, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_3, tick: 265, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_2, tick: 329, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 244}
  task_1: {agent: agent_0, tick: 430}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_4, tick: 158}
  task_4: {agent: agent_1, tick: 106}
  task_5: {agent: agent_4, tick: 263}
  task_6: {agent: agent_5, tick: 70}
  task_7: {agent: agent_4, tick: 447}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_6, tick: 242}
  task_11: {agent: agent_8, tick: 97}
  task_12: {agent: agent_2, tick: 107}
  task_13: {agent: agent_5, tick: 123}
  task_14: {agent: agent_8, tick: 441}
  task_15: {agent: agent_6, tick: 89}
  task_16: {agent: agent_5, tick: 231}
  task_17: {agent: agent_6, tick: 448}
  task_18: {agent: agent_7, tick: 107}
  task_19: {agent: agent_7, tick: 480}
  task_20: {agent: agent_9, tick: 240}
  task_21: {agent: agent_2, tick: 254}
  task_22: {agent: agent_5, tick: 185}
  task_23: {agent: agent_0, tick: 202}
  task_24: {agent: agent_8, tick: 229}
  task_25: {agent: agent_3, tick: 151}
  task_26: {agent: agent_1, tick: 187}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_2, tick: 187}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_8, tick: 129}
  task_32: {agent: agent_9, tick: 104}
  task_33: {agent: agent_3, tick: 472}
  task_34: {agent: agent_3, tick: 89}
  task_35: {agent: agent_6, tick: 187}
  task_36: {agent: agent_3, tick: 212}
  task_37: {agent: agent_1, tick: 75}
  task_38: {agent: agent_4, tick: 233}
  task_39: {agent: agent_9, tick: 398}
  task_40: {agent: agent_6, tick: 133}
  task_41: {agent: agent_5, tick: 430}
  task_42: {agent: agent_9, tick: 167}
  task_43: {agent: agent_7, tick: 230}
  task_44: {agent: agent_7, tick: 151}
  task_45: {agent: agent_7, tick: 400}
  task_46: {agent: agent_7, tick: 53}
  task_47: {agent: agent_2, tick: 327}
  task_48: {agent: agent_0, tick: 100}
  task_49: {agent: agent_8, tick: 74}
wall_time_s: 0.25591815
