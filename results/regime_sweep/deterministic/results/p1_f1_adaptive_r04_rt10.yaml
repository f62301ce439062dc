mission: problem_1
approach: adaptive
seed: 111004
makespan_ticks: 359
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 203, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 265}
  task_1: {agent: agent_4, tick: 118}
  task_2: {agent: agent_0, tick: 45}
  task_3: {agent: agent_0, tick: 129}
  task_4: {agent: agent_0, tick: 26}
  task_5: {agent: agent_0, tick: 340}
  task_6: {agent: agent_3, tick: 117}
  task_7: {agent: agent_2, tick: 95}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_7, tick: 187}
  task_10: {agent: agent_6, tick: 159}
  task_11: {agent: agent_7, tick: 136}
  task_12: {agent: agent_5, tick: 110}
  task_13: {agent: agent_6, tick: 125}
  task_14: {agent: agent_6, tick: 333}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_2, tick: 353}
  task_18: {agent: agent_5, tick: 295}
  task_19: {agent: agent_7, tick: 340}
  task_20: {agent: agent_9, tick: 148}
  task_21: {agent: agent_3, tick: 255}
  task_22: {agent: agent_6, tick: 262}
  task_23: {agent: agent_2, tick: 173}
  task_24: {agent: agent_8, tick: 147}
  task_25: {agent: agent_6, tick: 297}
  task_26: {agent: agent_1, tick: 204}
  task_27: {agent: agent_2, tick: 297}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_4, tick: 336}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_8, tick: 47}
  task_32: {agent: agent_0, tick: 193}
  task_33: {agent: agent_5, tick: 342}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_1, tick: 107}
  task_38: {agent: agent_0, tick: 311}
  task_39: {agent: agent_9, tick: 275}
  task_40: {agent: agent_6, tick: 78}
  task_41: {agent: agent_2, tick: 248}
  task_42: {agent: agent_9, tick: 199}
  task_43: {agent: agent_5, tick: 188}
  task_44: {agent: agent_5, tick: 245}
  task_45: {agent: agent_3, tick: 358}
  task_46: {agent: agent_3, tick: 280}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 181}
  task_49: {agent: agent_7, tick: 113}
wall_time_s: 0.168384038
