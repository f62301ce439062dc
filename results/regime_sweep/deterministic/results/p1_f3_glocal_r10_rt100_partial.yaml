mission: problem_1
approach: glocal
seed: 113010
makespan_ticks: 535
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 222, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_6, tick: 354, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 407, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 3}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 272}
  task_1: {agent: agent_6, tick: 27}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_4, tick: 196}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_6, tick: 67}
  task_6: {agent: agent_5, tick: 197}
  task_7: {agent: agent_1, tick: 197}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 62}
  task_10: {agent: agent_2, tick: 88}
  task_11: {agent: agent_7, tick: 112}
  task_12: {agent: agent_5, tick: 110}
  task_13: {agent: agent_2, tick: 190}
  task_14: {agent: agent_7, tick: 238}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_7, tick: 187}
  task_17: {agent: agent_6, tick: 238}
  task_18: {agent: agent_3, tick: 171}
  task_19: {agent: agent_5, tick: 279}
  task_20: {agent: agent_0, tick: 226}
  task_21: {agent: agent_6, tick: 131}
  task_22: {agent: agent_2, tick: 147}
  task_23: {agent: agent_3, tick: 90}
  task_24: {agent: agent_5, tick: 162}
  task_25: {agent: agent_7, tick: 267}
  task_26: {agent: agent_1, tick: 288}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_1, tick: 105}
  task_29: {agent: agent_3, tick: 192}
  task_30: {agent: agent_9, tick: 207}
  task_31: {agent: agent_7, tick: 144}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_2, tick: 534}
  task_34: {agent: agent_2, tick: 285}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_2, tick: 234}
  task_37: {agent: agent_0, tick: 120}
  task_38: {agent: agent_4, tick: 272}
  task_39: {agent: agent_9, tick: 284}
  task_40: {agent: agent_0, tick: 71}
  task_41: {agent: agent_6, tick: 289}
  task_42: {agent: agent_9, tick: 172}
  task_43: {agent: agent_8, tick: 175}
  task_44: {agent: agent_8, tick: 96}
  task_45: {agent: agent_8, tick: 245}
  task_46: {agent: agent_3, tick: 257}
  task_47: {agent: agent_9, tick: 112}
  task_48: {agent: agent_4, tick: 118}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.091372237
