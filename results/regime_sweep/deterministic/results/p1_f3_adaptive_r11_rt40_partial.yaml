mission: problem_1
approach: adaptive
seed: 113011
makespan_ticks: 401
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 215, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 343, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_3, tick: 350, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 3}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 154}
  task_1: {agent: agent_2, tick: 32}
  task_2: {agent: agent_2, tick: 215}
  task_3: {agent: agent_4, tick: 313}
  task_4: {agent: agent_1, tick: 106}
  task_5: {agent: agent_0, tick: 158}
  task_6: {agent: agent_3, tick: 237}
  task_7: {agent: agent_0, tick: 78}
  task_8: {agent: agent_3, tick: 120}
  task_9: {agent: agent_8, tick: 62}
  task_10: {agent: agent_2, tick: 400}
  task_11: {agent: agent_5, tick: 147}
  task_12: {agent: agent_3, tick: 169}
  task_13: {agent: agent_1, tick: 306}
  task_14: {agent: agent_5, tick: 365}
  task_15: {agent: agent_8, tick: 224}
  task_16: {agent: agent_6, tick: 249}
  task_17: {agent: agent_0, tick: 315}
  task_18: {agent: agent_8, tick: 109}
  task_19: {agent: agent_7, tick: 294}
  task_20: {agent: agent_9, tick: 168}
  task_21: {agent: agent_2, tick: 104}
  task_22: {agent: agent_3, tick: 316}
  task_23: {agent: agent_6, tick: 185}
  task_24: {agent: agent_7, tick: 223}
  task_25: {agent: agent_8, tick: 309}
  task_26: {agent: agent_4, tick: 232}
  task_27: {agent: agent_5, tick: 262}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_6, tick: 119}
  task_30: {agent: agent_9, tick: 85}
  task_31: {agent: agent_7, tick: 68}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 87}
  task_34: {agent: agent_5, tick: 299}
  task_35: {agent: agent_3, tick: 203}
  task_36: {agent: agent_2, tick: 285}
  task_37: {agent: agent_1, tick: 75}
  task_38: {agent: agent_1, tick: 200}
  task_39: {agent: agent_9, tick: 286}
  task_40: {agent: agent_2, tick: 293}
  task_41: {agent: agent_5, tick: 201}
  task_42: {agent: agent_9, tick: 218}
  task_43: {agent: agent_7, tick: 167}
  task_44: {agent: agent_8, tick: 153}
  task_45: {agent: agent_5, tick: 58}
  task_46: {agent: agent_6, tick: 38}
  task_47: {agent: agent_0, tick: 202}
  task_48: {agent: agent_2, tick: 185}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.099933724
