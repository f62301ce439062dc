mission: problem_1
approach: glocal
seed: 111001
makespan_ticks: 377
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 116, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 109}
  task_1: {agent: agent_4, tick: 77}
  task_2: {agent: agent_9, tick: 144}
  task_3: {agent: agent_4, tick: 200}
  task_4: {agent: agent_1, tick: 209}
  task_5: {agent: agent_4, tick: 118}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_6, tick: 120}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_7, tick: 139}
  task_10: {agent: agent_5, tick: 208}
  task_11: {agent: agent_3, tick: 174}
  task_12: {agent: agent_6, tick: 238}
  task_13: {agent: agent_5, tick: 285}
  task_14: {agent: agent_5, tick: 244}
  task_15: {agent: agent_7, tick: 97}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_3, tick: 251}
  task_19: {agent: agent_8, tick: 202}
  task_20: {agent: agent_0, tick: 74}
  task_21: {agent: agent_2, tick: 236}
  task_22: {agent: agent_5, tick: 186}
  task_23: {agent: agent_3, tick: 152}
  task_24: {agent: agent_6, tick: 188}
  task_25: {agent: agent_7, tick: 282}
  task_26: {agent: agent_0, tick: 193}
  task_27: {agent: agent_3, tick: 113}
  task_28: {agent: agent_4, tick: 279}
  task_29: {agent: agent_1, tick: 262}
  task_30: {agent: agent_9, tick: 160}
  task_31: {agent: agent_7, tick: 201}
  task_32: {agent: agent_9, tick: 227}
  task_33: {agent: agent_2, tick: 282}
  task_34: {agent: agent_3, tick: 58}
  task_35: {agent: agent_6, tick: 150}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_0, tick: 272}
  task_38: {agent: agent_2, tick: 166}
  task_39: {agent: agent_6, tick: 290}
  task_40: {agent: agent_0, tick: 290}
  task_41: {agent: agent_5, tick: 376}
  task_42: {agent: agent_0, tick: 125}
  task_43: {agent: agent_8, tick: 112}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 262}
  task_46: {agent: agent_5, tick: 39}
  task_47: {agent: agent_9, tick: 283}
  task_48: {agent: agent_1, tick: 174}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.097038948
