mission: problem_1
approach: glocal
seed: 113028
makespan_ticks: 623
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 152, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 332, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_3, tick: 443, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 3}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 212}
  task_1: {agent: agent_4, tick: 298}
  task_2: {agent: agent_0, tick: 236}
  task_3: {agent: agent_0, tick: 87}
  task_4: {agent: agent_3, tick: 53}
  task_5: {agent: agent_2, tick: 225}
  task_6: {agent: agent_5, tick: 272}
  task_7: {agent: agent_1, tick: 150}
  task_8: {agent: agent_3, tick: 131}
  task_9: {agent: agent_6, tick: 117}
  task_10: {agent: agent_5, tick: 160}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_3, tick: 228}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_7, tick: 208}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_7, tick: 279}
  task_17: {agent: agent_9, tick: 301}
  task_18: {agent: agent_8, tick: 253}
  task_19: {agent: agent_5, tick: 100}
  task_20: {agent: agent_9, tick: 151}
  task_21: {agent: agent_2, tick: 183}
  task_22: {agent: agent_5, tick: 220}
  task_23: {agent: agent_0, tick: 300}
  task_24: {agent: agent_3, tick: 280}
  task_25: {agent: agent_7, tick: 237}
  task_26: {agent: agent_2, tick: 71}
  task_27: {agent: agent_3, tick: 434}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_0, tick: 169}
  task_30: {agent: agent_0, tick: 220}
  task_31: {agent: agent_8, tick: 57}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 61}
  task_34: {agent: agent_2, tick: 566}
  task_35: {agent: agent_3, tick: 300}
  task_36: {agent: agent_1, tick: 244}
  task_37: {agent: agent_1, tick: 204}
  task_38: {agent: agent_4, tick: 269}
  task_39: {agent: agent_2, tick: 295}
  task_40: {agent: agent_9, tick: 217}
  task_41: {agent: agent_2, tick: 622}
  task_42: {agent: agent_2, tick: 118}
  task_43: {agent: agent_7, tick: 141}
  task_44: {agent: agent_8, tick: 142}
  task_45: {agent: agent_3, tick: 178}
  task_46: {agent: agent_8, tick: 199}
  task_47: {agent: agent_0, tick: 126}
  task_48: {agent: agent_4, tick: 158}
  task_49: {agent: agent_8, tick: 99}
wall_time_s: 0.105636289
