mission: problem_1
approach: glocal
seed: 113027
makespan_ticks: 381
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 129, repaired_by: agents, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_2, tick: 234, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_2, tick: 323, repaired_by: agents, cause: injected, kind: partial, capability: lidar}
replans: {planner: 0, agents: 3}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 127}
  task_1: {agent: agent_1, tick: 155}
  task_2: {agent: agent_9, tick: 199}
  task_3: {agent: agent_2, tick: 311}
  task_4: {agent: agent_0, tick: 26}
  task_5: {agent: agent_1, tick: 312}
  task_6: {agent: agent_2, tick: 151}
  task_7: {agent: agent_4, tick: 131}
  task_8: {agent: agent_3, tick: 299}
  task_9: {agent: agent_6, tick: 107}
  task_10: {agent: agent_3, tick: 129}
  task_11: {agent: agent_7, tick: 132}
  task_12: {agent: agent_3, tick: 241}
  task_13: {agent: agent_4, tick: 184}
  task_14: {agent: agent_8, tick: 87}
  task_15: {agent: agent_7, tick: 222}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_9, tick: 139}
  task_18: {agent: agent_5, tick: 174}
  task_19: {agent: agent_8, tick: 238}
  task_20: {agent: agent_0, tick: 292}
  task_21: {agent: agent_5, tick: 297}
  task_22: {agent: agent_2, tick: 98}
  task_23: {agent: agent_0, tick: 118}
  task_24: {agent: agent_8, tick: 166}
  task_25: {agent: agent_3, tick: 97}
  task_26: {agent: agent_4, tick: 297}
  task_27: {agent: agent_6, tick: 238}
  task_28: {agent: agent_0, tick: 79}
  task_29: {agent: agent_4, tick: 380}
  task_30: {agent: agent_9, tick: 215}
  task_31: {agent: agent_7, tick: 113}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 87}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_3, tick: 190}
  task_36: {agent: agent_6, tick: 295}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 282}
  task_39: {agent: agent_9, tick: 292}
  task_40: {agent: agent_0, tick: 175}
  task_41: {agent: agent_6, tick: 190}
  task_42: {agent: agent_2, tick: 232}
  task_43: {agent: agent_7, tick: 292}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 298}
  task_46: {agent: agent_5, tick: 39}
  task_47: {agent: agent_6, tick: 45}
  task_48: {agent: agent_1, tick: 218}
  task_49: {agent: agent_7, tick: 68}
wall_time_s: 0.092500167
