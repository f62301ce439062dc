mission: problem_1
approach: planner
seed: 111028
makespan_ticks: 340
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 71, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 53}
  task_1: {agent: agent_0, tick: 214}
  task_2: {agent: agent_2, tick: 178}
  task_3: {agent: agent_4, tick: 172}
  task_4: {agent: agent_4, tick: 282}
  task_5: {agent: agent_0, tick: 130}
  task_6: {agent: agent_6, tick: 236}
  task_7: {agent: agent_1, tick: 334}
  task_8: {agent: agent_5, tick: 193}
  task_9: {agent: agent_7, tick: 192}
  task_10: {agent: agent_3, tick: 338}
  task_11: {agent: agent_7, tick: 232}
  task_12: {agent: agent_5, tick: 242}
  task_13: {agent: agent_1, tick: 261}
  task_14: {agent: agent_3, tick: 258}
  task_15: {agent: agent_7, tick: 150}
  task_16: {agent: agent_3, tick: 207}
  task_17: {agent: agent_2, tick: 320}
  task_18: {agent: agent_7, tick: 309}
  task_19: {agent: agent_8, tick: 218}
  task_20: {agent: agent_9, tick: 254}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_3, tick: 317}
  task_23: {agent: agent_4, tick: 338}
  task_24: {agent: agent_8, tick: 146}
  task_25: {agent: agent_6, tick: 335}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 130}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_1, tick: 146}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_3, tick: 164}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 338}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 265}
  task_36: {agent: agent_0, tick: 339}
  task_37: {agent: agent_0, tick: 299}
  task_38: {agent: agent_0, tick: 185}
  task_39: {agent: agent_9, tick: 173}
  task_40: {agent: agent_9, tick: 321}
  task_41: {agent: agent_2, tick: 269}
  task_42: {agent: agent_6, tick: 166}
  task_43: {agent: agent_8, tick: 308}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 134}
  task_46: {agent: agent_6, tick: 107}
  task_47: {agent: agent_2, tick: 128}
  task_48: {agent: agent_4, tick: 247}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.224656307
