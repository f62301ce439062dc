mission: problem_1
approach: planner
seed: 111028
makespan_ticks: 322
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 71, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 53}
  task_1: {agent: agent_0, tick: 196}
  task_2: {agent: agent_2, tick: 160}
  task_3: {agent: agent_4, tick: 154}
  task_4: {agent: agent_4, tick: 264}
  task_5: {agent: agent_0, tick: 112}
  task_6: {agent: agent_6, tick: 212}
  task_7: {agent: agent_1, tick: 316}
  task_8: {agent: agent_5, tick: 175}
  task_9: {agent: agent_7, tick: 139}
  task_10: {agent: agent_3, tick: 289}
  task_11: {agent: agent_7, tick: 179}
  task_12: {agent: agent_5, tick: 224}
  task_13: {agent: agent_1, tick: 243}
  task_14: {agent: agent_3, tick: 209}
  task_15: {agent: agent_7, tick: 97}
  task_16: {agent: agent_3, tick: 158}
  task_17: {agent: agent_2, tick: 302}
  task_18: {agent: agent_7, tick: 256}
  task_19: {agent: agent_8, tick: 200}
  task_20: {agent: agent_9, tick: 236}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_3, tick: 267}
  task_23: {agent: agent_4, tick: 320}
  task_24: {agent: agent_8, tick: 128}
  task_25: {agent: agent_6, tick: 312}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 81}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_1, tick: 128}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_3, tick: 115}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 320}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 242}
  task_36: {agent: agent_0, tick: 321}
  task_37: {agent: agent_0, tick: 281}
  task_38: {agent: agent_0, tick: 167}
  task_39: {agent: agent_9, tick: 155}
  task_40: {agent: agent_9, tick: 303}
  task_41: {agent: agent_2, tick: 251}
  task_42: {agent: agent_6, tick: 143}
  task_43: {agent: agent_8, tick: 290}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 116}
  task_46: {agent: agent_6, tick: 84}
  task_47: {agent: agent_2, tick: 110}
  task_48: {agent: agent_4, tick: 229}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.396189438
