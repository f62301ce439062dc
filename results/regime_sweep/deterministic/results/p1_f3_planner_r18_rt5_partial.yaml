mission: problem_1
approach: planner
seed: 113018
makespan_ticks: 437
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 132, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_2, tick: 273, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_5, tick: 334, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 62}
  task_1: {agent: agent_0, tick: 167}
  task_2: {agent: agent_2, tick: 249}
  task_3: {agent: agent_6, tick: 398}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_1, tick: 181}
  task_6: {agent: agent_6, tick: 242}
  task_7: {agent: agent_4, tick: 408}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_7, tick: 116}
  task_10: {agent: agent_2, tick: 436}
  task_11: {agent: agent_7, tick: 180}
  task_12: {agent: agent_2, tick: 195}
  task_13: {agent: agent_1, tick: 391}
  task_14: {agent: agent_5, tick: 374}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_8, tick: 251}
  task_17: {agent: agent_9, tick: 373}
  task_18: {agent: agent_7, tick: 76}
  task_19: {agent: agent_7, tick: 328}
  task_20: {agent: agent_9, tick: 100}
  task_21: {agent: agent_6, tick: 94}
  task_22: {agent: agent_5, tick: 186}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_5, tick: 77}
  task_25: {agent: agent_8, tick: 308}
  task_26: {agent: agent_1, tick: 260}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_4, tick: 215}
  task_30: {agent: agent_2, tick: 233}
  task_31: {agent: agent_8, tick: 207}
  task_32: {agent: agent_9, tick: 199}
  task_33: {agent: agent_3, tick: 222}
  task_34: {agent: agent_5, tick: 261}
  task_35: {agent: agent_6, tick: 272}
  task_36: {agent: agent_4, tick: 116}
  task_37: {agent: agent_4, tick: 320}
  task_38: {agent: agent_0, tick: 119}
  task_39: {agent: agent_0, tick: 230}
  task_40: {agent: agent_0, tick: 311}
  task_41: {agent: agent_3, tick: 97}
  task_42: {agent: agent_2, tick: 109}
  task_43: {agent: agent_6, tick: 203}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 392}
  task_46: {agent: agent_3, tick: 256}
  task_47: {agent: agent_6, tick: 45}
  task_48: {agent: agent_3, tick: 395}
  task_49: {agent: agent_7, tick: 157}
wall_time_s: 0.32529761
