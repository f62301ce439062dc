mission: problem_1
approach: glocal
seed: 113006
makespan_ticks: 386
tick_s: 1.0
failures:
  - {agent: agent_7, tick: 236, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_8, tick: 279, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_3, tick: 300, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 3}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 192}
  task_1: {agent: agent_5, tick: 184}
  task_2: {agent: agent_0, tick: 33}
  task_3: {agent: agent_1, tick: 171}
  task_4: {agent: agent_5, tick: 222}
  task_5: {agent: agent_1, tick: 285}
  task_6: {agent: agent_5, tick: 275}
  task_7: {agent: agent_4, tick: 195}
  task_8: {agent: agent_2, tick: 142}
  task_9: {agent: agent_6, tick: 233}
  task_10: {agent: agent_5, tick: 385}
  task_11: {agent: agent_6, tick: 182}
  task_12: {agent: agent_2, tick: 84}
  task_13: {agent: agent_3, tick: 169}
  task_14: {agent: agent_3, tick: 260}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_3, tick: 109}
  task_17: {agent: agent_9, tick: 288}
  task_18: {agent: agent_5, tick: 93}
  task_19: {agent: agent_8, tick: 240}
  task_20: {agent: agent_9, tick: 138}
  task_21: {agent: agent_2, tick: 270}
  task_22: {agent: agent_3, tick: 231}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_5, tick: 329}
  task_25: {agent: agent_3, tick: 290}
  task_26: {agent: agent_4, tick: 286}
  task_27: {agent: agent_6, tick: 111}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_0, tick: 133}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_7, tick: 68}
  task_32: {agent: agent_0, tick: 95}
  task_33: {agent: agent_6, tick: 299}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_3, tick: 82}
  task_37: {agent: agent_4, tick: 127}
  task_38: {agent: agent_0, tick: 229}
  task_39: {agent: agent_0, tick: 292}
  task_40: {agent: agent_9, tick: 205}
  task_41: {agent: agent_6, tick: 155}
  task_42: {agent: agent_9, tick: 66}
  task_43: {agent: agent_7, tick: 199}
  task_44: {agent: agent_5, tick: 137}
  task_45: {agent: agent_8, tick: 161}
  task_46: {agent: agent_5, tick: 39}
  task_47: {agent: agent_2, tick: 300}
  task_48: {agent: agent_1, tick: 246}
  task_49: {agent: agent_7, tick: 110}
wall_time_s: 0.091241483
