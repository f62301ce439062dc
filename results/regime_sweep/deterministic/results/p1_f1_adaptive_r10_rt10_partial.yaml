mission: problem_1
approach: adaptive
seed: 111010
makespan_ticks: 326
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 225, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_6, tick: 59}
  task_1: {agent: agent_0, tick: 97}
  task_2: {agent: agent_9, tick: 144}
  task_3: {agent: agent_1, tick: 135}
  task_4: {agent: agent_0, tick: 292}
  task_5: {agent: agent_0, tick: 174}
  task_6: {agent: agent_2, tick: 43}
  task_7: {agent: agent_4, tick: 189}
  task_8: {agent: agent_6, tick: 117}
  task_9: {agent: agent_7, tick: 229}
  task_10: {agent: agent_2, tick: 122}
  task_11: {agent: agent_5, tick: 129}
  task_12: {agent: agent_6, tick: 166}
  task_13: {agent: agent_4, tick: 242}
  task_14: {agent: agent_7, tick: 89}
  task_15: {agent: agent_8, tick: 104}
  task_16: {agent: agent_5, tick: 325}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_7, tick: 276}
  task_19: {agent: agent_6, tick: 236}
  task_20: {agent: agent_0, tick: 74}
  task_21: {agent: agent_3, tick: 255}
  task_22: {agent: agent_2, tick: 182}
  task_23: {agent: agent_5, tick: 155}
  task_24: {agent: agent_8, tick: 230}
  task_25: {agent: agent_7, tick: 118}
  task_26: {agent: agent_1, tick: 212}
  task_27: {agent: agent_5, tick: 292}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_3, tick: 149}
  task_30: {agent: agent_0, tick: 274}
  task_31: {agent: agent_5, tick: 241}
  task_32: {agent: agent_9, tick: 289}
  task_33: {agent: agent_3, tick: 197}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 59}
  task_36: {agent: agent_4, tick: 286}
  task_37: {agent: agent_4, tick: 122}
  task_38: {agent: agent_0, tick: 229}
  task_39: {agent: agent_6, tick: 289}
  task_40: {agent: agent_2, tick: 73}
  task_41: {agent: agent_5, tick: 210}
  task_42: {agent: agent_0, tick: 141}
  task_43: {agent: agent_8, tick: 174}
  task_44: {agent: agent_3, tick: 109}
  task_45: {agent: agent_8, tick: 293}
  task_46: {agent: agent_3, tick: 280}
  task_47: {agent: agent_9, tick: 208}
  task_48: {agent: agent_1, tick: 275}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.089847309
