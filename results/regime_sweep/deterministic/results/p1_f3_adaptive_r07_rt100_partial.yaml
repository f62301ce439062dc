mission: problem_1
approach: adaptive
seed: 113007
makespan_ticks: 518
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 171, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_3, tick: 351, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_2, tick: 390, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 3}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 222}
  task_1: {agent: agent_6, tick: 143}
  task_2: {agent: agent_9, tick: 159}
  task_3: {agent: agent_1, tick: 289}
  task_4: {agent: agent_1, tick: 127}
  task_5: {agent: agent_4, tick: 309}
  task_6: {agent: agent_3, tick: 163}
  task_7: {agent: agent_5, tick: 176}
  task_8: {agent: agent_6, tick: 122}
  task_9: {agent: agent_7, tick: 125}
  task_10: {agent: agent_2, tick: 156}
  task_11: {agent: agent_7, tick: 187}
  task_12: {agent: agent_3, tick: 263}
  task_13: {agent: agent_2, tick: 258}
  task_14: {agent: agent_8, tick: 312}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_7, tick: 236}
  task_17: {agent: agent_0, tick: 312}
  task_18: {agent: agent_7, tick: 49}
  task_19: {agent: agent_8, tick: 239}
  task_20: {agent: agent_0, tick: 127}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_2, tick: 215}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_3, tick: 213}
  task_25: {agent: agent_7, tick: 283}
  task_26: {agent: agent_1, tick: 208}
  task_27: {agent: agent_5, tick: 267}
  task_28: {agent: agent_1, tick: 104}
  task_29: {agent: agent_6, tick: 204}
  task_30: {agent: agent_0, tick: 162}
  task_31: {agent: agent_3, tick: 86}
  task_32: {agent: agent_0, tick: 229}
  task_33: {agent: agent_5, tick: 517}
  task_34: {agent: agent_5, tick: 304}
  task_35: {agent: agent_2, tick: 100}
  task_36: {agent: agent_2, tick: 302}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_4, tick: 279}
  task_39: {agent: agent_9, tick: 97}
  task_40: {agent: agent_2, tick: 46}
  task_41: {agent: agent_3, tick: 55}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_8, tick: 150}
  task_44: {agent: agent_7, tick: 92}
  task_45: {agent: agent_3, tick: 310}
  task_46: {agent: agent_6, tick: 38}
  task_47: {agent: agent_6, tick: 254}
  task_48: {agent: agent_4, tick: 168}
  task_49: {agent: agent_7, tick: 164}
wall_time_s: 0.095106897
