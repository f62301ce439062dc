mission: problem_1
approach: adaptive
seed: 113004
makespan_ticks: 358
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 198, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_9, tick: 230, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_5, tick: 286, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 1, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 200}
  task_1: {agent: agent_6, tick: 209}
  task_2: {agent: agent_9, tick: 32}
  task_3: {agent: agent_0, tick: 171}
  task_4: {agent: agent_4, tick: 38}
  task_5: {agent: agent_1, tick: 148}
  task_6: {agent: agent_3, tick: 154}
  task_7: {agent: agent_3, tick: 131}
  task_8: {agent: agent_6, tick: 129}
  task_9: {agent: agent_5, tick: 186}
  task_10: {agent: agent_3, tick: 292}
  task_11: {agent: agent_7, tick: 109}
  task_12: {agent: agent_6, tick: 290}
  task_13: {agent: agent_2, tick: 280}
  task_14: {agent: agent_8, tick: 191}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_8, tick: 140}
  task_17: {agent: agent_2, tick: 100}
  task_18: {agent: agent_5, tick: 110}
  task_19: {agent: agent_8, tick: 294}
  task_20: {agent: agent_9, tick: 118}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_3, tick: 270}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 207}
  task_25: {agent: agent_3, tick: 326}
  task_26: {agent: agent_1, tick: 310}
  task_27: {agent: agent_2, tick: 200}
  task_28: {agent: agent_4, tick: 166}
  task_29: {agent: agent_5, tick: 222}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_7, tick: 90}
  task_32: {agent: agent_0, tick: 314}
  task_33: {agent: agent_5, tick: 269}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_3, tick: 184}
  task_36: {agent: agent_2, tick: 324}
  task_37: {agent: agent_4, tick: 102}
  task_38: {agent: agent_6, tick: 66}
  task_39: {agent: agent_6, tick: 342}
  task_40: {agent: agent_2, tick: 331}
  task_41: {agent: agent_2, tick: 152}
  task_42: {agent: agent_9, tick: 169}
  task_43: {agent: agent_7, tick: 278}
  task_44: {agent: agent_5, tick: 153}
  task_45: {agent: agent_6, tick: 175}
  task_46: {agent: agent_7, tick: 357}
  task_47: {agent: agent_0, tick: 211}
  task_48: {agent: agent_0, tick: 93}
  task_49: {agent: agent_7, tick: 46}
wall_time_s: 0.159643885
