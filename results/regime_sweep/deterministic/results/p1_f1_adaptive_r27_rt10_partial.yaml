mission: problem_1
approach: adaptive
seed: 111027
makespan_ticks: 328
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 184, repaired_by: agents, cause: injected, kind: partial, capability: lidar}
replans: {planner: 0, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 202}
  task_1: {agent: agent_0, tick: 27}
  task_2: {agent: agent_0, tick: 72}
  task_3: {agent: agent_4, tick: 294}
  task_4: {agent: agent_3, tick: 134}
  task_5: {agent: agent_1, tick: 288}
  task_6: {agent: agent_3, tick: 241}
  task_7: {agent: agent_0, tick: 295}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_7, tick: 172}
  task_10: {agent: agent_5, tick: 255}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_2, tick: 260}
  task_13: {agent: agent_6, tick: 241}
  task_14: {agent: agent_5, tick: 227}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_7, tick: 245}
  task_17: {agent: agent_9, tick: 139}
  task_18: {agent: agent_7, tick: 132}
  task_19: {agent: agent_6, tick: 103}
  task_20: {agent: agent_0, tick: 206}
  task_21: {agent: agent_2, tick: 175}
  task_22: {agent: agent_6, tick: 198}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_3, tick: 291}
  task_25: {agent: agent_7, tick: 293}
  task_26: {agent: agent_4, tick: 152}
  task_27: {agent: agent_6, tick: 327}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_1, tick: 111}
  task_30: {agent: agent_0, tick: 56}
  task_31: {agent: agent_8, tick: 57}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_2, tick: 87}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 294}
  task_36: {agent: agent_5, tick: 183}
  task_37: {agent: agent_5, tick: 143}
  task_38: {agent: agent_1, tick: 258}
  task_39: {agent: agent_9, tick: 295}
  task_40: {agent: agent_9, tick: 193}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_0, tick: 134}
  task_43: {agent: agent_3, tick: 202}
  task_44: {agent: agent_8, tick: 142}
  task_45: {agent: agent_8, tick: 277}
  task_46: {agent: agent_8, tick: 199}
  task_47: {agent: agent_2, tick: 125}
  task_48: {agent: agent_4, tick: 216}
  task_49: {agent: agent_8, tick: 99}
wall_time_s: 0.096217742
