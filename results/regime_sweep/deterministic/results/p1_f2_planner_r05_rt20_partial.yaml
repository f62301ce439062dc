mission: problem_1
approach: planner
seed: 112005
makespan_ticks: 400
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 68, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_5, tick: 201, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 337}
  task_1: {agent: agent_4, tick: 138}
  task_2: {agent: agent_9, tick: 197}
  task_3: {agent: agent_1, tick: 399}
  task_4: {agent: agent_0, tick: 230}
  task_5: {agent: agent_1, tick: 317}
  task_6: {agent: agent_3, tick: 164}
  task_7: {agent: agent_4, tick: 336}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_6, tick: 258}
  task_10: {agent: agent_3, tick: 391}
  task_11: {agent: agent_8, tick: 193}
  task_12: {agent: agent_2, tick: 277}
  task_13: {agent: agent_4, tick: 389}
  task_14: {agent: agent_3, tick: 311}
  task_15: {agent: agent_5, tick: 147}
  task_16: {agent: agent_5, tick: 261}
  task_17: {agent: agent_6, tick: 329}
  task_18: {agent: agent_7, tick: 364}
  task_19: {agent: agent_7, tick: 196}
  task_20: {agent: agent_2, tick: 156}
  task_21: {agent: agent_6, tick: 137}
  task_22: {agent: agent_3, tick: 370}
  task_23: {agent: agent_6, tick: 345}
  task_24: {agent: agent_8, tick: 395}
  task_25: {agent: agent_8, tick: 301}
  task_26: {agent: agent_1, tick: 150}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_4, tick: 199}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_5, tick: 346}
  task_32: {agent: agent_9, tick: 173}
  task_33: {agent: agent_6, tick: 184}
  task_34: {agent: agent_5, tick: 297}
  task_35: {agent: agent_2, tick: 394}
  task_36: {agent: agent_0, tick: 294}
  task_37: {agent: agent_0, tick: 345}
  task_38: {agent: agent_0, tick: 161}
  task_39: {agent: agent_9, tick: 368}
  task_40: {agent: agent_9, tick: 266}
  task_41: {agent: agent_5, tick: 390}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_8, tick: 139}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_7, tick: 277}
  task_46: {agent: agent_6, tick: 38}
  task_47: {agent: agent_6, tick: 64}
  task_48: {agent: agent_1, tick: 277}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.264985528
