mission: problem_1
approach: adaptive
seed: 112013
makespan_ticks: 368
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 220, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 253, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 252}
  task_1: {agent: agent_0, tick: 85}
  task_2: {agent: agent_9, tick: 148}
  task_3: {agent: agent_6, tick: 71}
  task_4: {agent: agent_2, tick: 163}
  task_5: {agent: agent_4, tick: 290}
  task_6: {agent: agent_2, tick: 250}
  task_7: {agent: agent_5, tick: 205}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_7, tick: 59}
  task_10: {agent: agent_3, tick: 332}
  task_11: {agent: agent_7, tick: 120}
  task_12: {agent: agent_5, tick: 127}
  task_13: {agent: agent_4, tick: 98}
  task_14: {agent: agent_8, tick: 259}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_9, tick: 279}
  task_18: {agent: agent_6, tick: 219}
  task_19: {agent: agent_8, tick: 186}
  task_20: {agent: agent_0, tick: 150}
  task_21: {agent: agent_2, tick: 367}
  task_22: {agent: agent_3, tick: 310}
  task_23: {agent: agent_1, tick: 276}
  task_24: {agent: agent_5, tick: 77}
  task_25: {agent: agent_8, tick: 289}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 115}
  task_28: {agent: agent_1, tick: 237}
  task_29: {agent: agent_6, tick: 186}
  task_30: {agent: agent_2, tick: 288}
  task_31: {agent: agent_3, tick: 148}
  task_32: {agent: agent_2, tick: 141}
  task_33: {agent: agent_6, tick: 154}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 216}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_4, tick: 157}
  task_38: {agent: agent_1, tick: 139}
  task_39: {agent: agent_0, tick: 290}
  task_40: {agent: agent_9, tick: 196}
  task_41: {agent: agent_3, tick: 192}
  task_42: {agent: agent_9, tick: 111}
  task_43: {agent: agent_7, tick: 216}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 286}
  task_46: {agent: agent_6, tick: 105}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 222}
  task_49: {agent: agent_7, tick: 98}
wall_time_s: 0.090079302
