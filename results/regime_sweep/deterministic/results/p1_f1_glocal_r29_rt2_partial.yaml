mission: problem_1
approach: glocal
seed: 111029
makespan_ticks: 359
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 171, repaired_by: agents, cause: injected, kind: partial, capability: lidar}
replans: {planner: 0, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 82}
  task_1: {agent: agent_2, tick: 32}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_4, tick: 158}
  task_4: {agent: agent_4, tick: 194}
  task_5: {agent: agent_1, tick: 228}
  task_6: {agent: agent_3, tick: 164}
  task_7: {agent: agent_0, tick: 152}
  task_8: {agent: agent_2, tick: 198}
  task_9: {agent: agent_8, tick: 113}
  task_10: {agent: agent_2, tick: 297}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_6, tick: 179}
  task_13: {agent: agent_0, tick: 260}
  task_14: {agent: agent_5, tick: 204}
  task_15: {agent: agent_7, tick: 299}
  task_16: {agent: agent_5, tick: 149}
  task_17: {agent: agent_9, tick: 299}
  task_18: {agent: agent_3, tick: 255}
  task_19: {agent: agent_6, tick: 302}
  task_20: {agent: agent_2, tick: 149}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_5, tick: 263}
  task_23: {agent: agent_4, tick: 286}
  task_24: {agent: agent_6, tick: 231}
  task_25: {agent: agent_8, tick: 276}
  task_26: {agent: agent_1, tick: 126}
  task_27: {agent: agent_5, tick: 115}
  task_28: {agent: agent_4, tick: 247}
  task_29: {agent: agent_4, tick: 76}
  task_30: {agent: agent_0, tick: 358}
  task_31: {agent: agent_8, tick: 196}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_3, tick: 302}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 242}
  task_36: {agent: agent_0, tick: 211}
  task_37: {agent: agent_0, tick: 319}
  task_38: {agent: agent_1, tick: 284}
  task_39: {agent: agent_9, tick: 162}
  task_40: {agent: agent_0, tick: 183}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_7, tick: 221}
  task_44: {agent: agent_8, tick: 80}
  task_45: {agent: agent_7, tick: 131}
  task_46: {agent: agent_7, tick: 53}
  task_47: {agent: agent_6, tick: 89}
  task_48: {agent: agent_1, tick: 189}
  task_49: {agent: agent_8, tick: 152}
wall_time_s: 0.095756089
