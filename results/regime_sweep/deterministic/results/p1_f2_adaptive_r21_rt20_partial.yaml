mission: problem_1
approach: adaptive
seed: 112021
makespan_ticks: 365
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 85, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_6, tick: 209, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 277}
  task_1: {agent: agent_1, tick: 187}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_0, tick: 204}
  task_4: {agent: agent_0, tick: 37}
  task_5: {agent: agent_6, tick: 37}
  task_6: {agent: agent_5, tick: 273}
  task_7: {agent: agent_1, tick: 277}
  task_8: {agent: agent_5, tick: 117}
  task_9: {agent: agent_8, tick: 97}
  task_10: {agent: agent_2, tick: 68}
  task_11: {agent: agent_8, tick: 46}
  task_12: {agent: agent_5, tick: 165}
  task_13: {agent: agent_3, tick: 184}
  task_14: {agent: agent_7, tick: 251}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_3, tick: 124}
  task_17: {agent: agent_6, tick: 242}
  task_18: {agent: agent_8, tick: 144}
  task_19: {agent: agent_7, tick: 178}
  task_20: {agent: agent_9, tick: 184}
  task_21: {agent: agent_2, tick: 281}
  task_22: {agent: agent_2, tick: 128}
  task_23: {agent: agent_6, tick: 204}
  task_24: {agent: agent_5, tick: 238}
  task_25: {agent: agent_7, tick: 280}
  task_26: {agent: agent_1, tick: 166}
  task_27: {agent: agent_5, tick: 364}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_0, tick: 241}
  task_30: {agent: agent_0, tick: 60}
  task_31: {agent: agent_6, tick: 277}
  task_32: {agent: agent_0, tick: 127}
  task_33: {agent: agent_6, tick: 122}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 199}
  task_36: {agent: agent_3, tick: 228}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_4, tick: 232}
  task_39: {agent: agent_9, tick: 238}
  task_40: {agent: agent_2, tick: 162}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_9, tick: 111}
  task_43: {agent: agent_8, tick: 267}
  task_44: {agent: agent_8, tick: 187}
  task_45: {agent: agent_5, tick: 58}
  task_46: {agent: agent_6, tick: 73}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 168}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.257049546
