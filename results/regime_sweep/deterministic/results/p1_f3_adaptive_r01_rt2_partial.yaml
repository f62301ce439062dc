mission: problem_1
approach: adaptive
seed: 113001
makespan_ticks: 401
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 137, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_3, tick: 293, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 316, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 378}
  task_1: {agent: agent_5, tick: 82}
  task_2: {agent: agent_9, tick: 32}
  task_3: {agent: agent_1, tick: 192}
  task_4: {agent: agent_6, tick: 35}
  task_5: {agent: agent_4, tick: 280}
  task_6: {agent: agent_2, tick: 187}
  task_7: {agent: agent_4, tick: 127}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 292}
  task_10: {agent: agent_2, tick: 120}
  task_11: {agent: agent_8, tick: 241}
  task_12: {agent: agent_3, tick: 345}
  task_13: {agent: agent_5, tick: 276}
  task_14: {agent: agent_7, tick: 175}
  task_15: {agent: agent_6, tick: 97}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_9, tick: 281}
  task_18: {agent: agent_7, tick: 293}
  task_19: {agent: agent_8, tick: 150}
  task_20: {agent: agent_0, tick: 273}
  task_21: {agent: agent_6, tick: 184}
  task_22: {agent: agent_2, tick: 98}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_8, tick: 400}
  task_25: {agent: agent_5, tick: 315}
  task_26: {agent: agent_4, tick: 395}
  task_27: {agent: agent_3, tick: 196}
  task_28: {agent: agent_0, tick: 73}
  task_29: {agent: agent_1, tick: 111}
  task_30: {agent: agent_9, tick: 192}
  task_31: {agent: agent_3, tick: 146}
  task_32: {agent: agent_9, tick: 93}
  task_33: {agent: agent_2, tick: 325}
  task_34: {agent: agent_3, tick: 58}
  task_35: {agent: agent_3, tick: 276}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_5, tick: 224}
  task_38: {agent: agent_4, tick: 251}
  task_39: {agent: agent_6, tick: 382}
  task_40: {agent: agent_0, tick: 156}
  task_41: {agent: agent_3, tick: 114}
  task_42: {agent: agent_9, tick: 157}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_7, tick: 359}
  task_45: {agent: agent_6, tick: 287}
  task_46: {agent: agent_6, tick: 209}
  task_47: {agent: agent_2, tick: 279}
  task_48: {agent: agent_1, tick: 267}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.329765025
