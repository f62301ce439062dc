mission: problem_1
approach: glocal
seed: 111022
makespan_ticks: 481
tick_s: 1.0
failures:
  - {agent: agent_7, tick: 164, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_6, tick: 59}
  task_1: {agent: agent_4, tick: 77}
  task_2: {agent: agent_9, tick: 199}
  task_3: {agent: agent_4, tick: 276}
  task_4: {agent: agent_0, tick: 195}
  task_5: {agent: agent_0, tick: 52}
  task_6: {agent: agent_5, tick: 70}
  task_7: {agent: agent_1, tick: 199}
  task_8: {agent: agent_6, tick: 211}
  task_9: {agent: agent_8, tick: 62}
  task_10: {agent: agent_5, tick: 171}
  task_11: {agent: agent_8, tick: 168}
  task_12: {agent: agent_6, tick: 153}
  task_13: {agent: agent_1, tick: 127}
  task_14: {agent: agent_5, tick: 207}
  task_15: {agent: agent_7, tick: 97}
  task_16: {agent: agent_8, tick: 243}
  task_17: {agent: agent_9, tick: 139}
  task_18: {agent: agent_8, tick: 109}
  task_19: {agent: agent_6, tick: 480}
  task_20: {agent: agent_2, tick: 222}
  task_21: {agent: agent_3, tick: 290}
  task_22: {agent: agent_5, tick: 149}
  task_23: {agent: agent_1, tick: 277}
  task_24: {agent: agent_6, tick: 408}
  task_25: {agent: agent_8, tick: 291}
  task_26: {agent: agent_6, tick: 279}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_3, tick: 162}
  task_29: {agent: agent_4, tick: 195}
  task_30: {agent: agent_0, tick: 217}
  task_31: {agent: agent_8, tick: 200}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_2, tick: 87}
  task_34: {agent: agent_5, tick: 273}
  task_35: {agent: agent_2, tick: 270}
  task_36: {agent: agent_0, tick: 286}
  task_37: {agent: agent_1, tick: 75}
  task_38: {agent: agent_0, tick: 108}
  task_39: {agent: agent_9, tick: 282}
  task_40: {agent: agent_0, tick: 293}
  task_41: {agent: agent_3, tick: 97}
  task_42: {agent: agent_0, tick: 154}
  task_43: {agent: agent_6, tick: 353}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_6, tick: 103}
  task_46: {agent: agent_3, tick: 239}
  task_47: {agent: agent_2, tick: 125}
  task_48: {agent: agent_4, tick: 140}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.102140833
