mission: problem_1
approach: glocal
seed: 113015
makespan_ticks: 406
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 148, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_3, tick: 248, repaired_by: agents, cause: injected, kind: partial, capability: camera}
  - {agent: agent_2, tick: 317, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 3}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 296}
  task_1: {agent: agent_1, tick: 245}
  task_2: {agent: agent_9, tick: 162}
  task_3: {agent: agent_1, tick: 207}
  task_4: {agent: agent_4, tick: 219}
  task_5: {agent: agent_0, tick: 232}
  task_6: {agent: agent_6, tick: 329}
  task_7: {agent: agent_2, tick: 289}
  task_8: {agent: agent_6, tick: 164}
  task_9: {agent: agent_8, tick: 62}
  task_10: {agent: agent_2, tick: 120}
  task_11: {agent: agent_5, tick: 210}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_4, tick: 296}
  task_14: {agent: agent_7, tick: 231}
  task_15: {agent: agent_8, tick: 230}
  task_16: {agent: agent_7, tick: 303}
  task_17: {agent: agent_0, tick: 97}
  task_18: {agent: agent_8, tick: 291}
  task_19: {agent: agent_7, tick: 158}
  task_20: {agent: agent_6, tick: 226}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_2, tick: 179}
  task_23: {agent: agent_3, tick: 128}
  task_24: {agent: agent_6, tick: 294}
  task_25: {agent: agent_7, tick: 260}
  task_26: {agent: agent_1, tick: 126}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 121}
  task_29: {agent: agent_0, tick: 168}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_5, tick: 242}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 135}
  task_34: {agent: agent_6, tick: 405}
  task_35: {agent: agent_3, tick: 268}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_4, tick: 187}
  task_38: {agent: agent_0, tick: 288}
  task_39: {agent: agent_9, tick: 292}
  task_40: {agent: agent_2, tick: 213}
  task_41: {agent: agent_3, tick: 97}
  task_42: {agent: agent_9, tick: 224}
  task_43: {agent: agent_8, tick: 153}
  task_44: {agent: agent_3, tick: 192}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_5, tick: 87}
  task_47: {agent: agent_9, tick: 112}
  task_48: {agent: agent_6, tick: 107}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.113428738
