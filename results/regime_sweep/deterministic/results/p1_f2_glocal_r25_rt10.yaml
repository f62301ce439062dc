mission: problem_1
approach: glocal
seed: 112025
makespan_ticks: 374
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 165, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_0, tick: 226, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 284}
  task_1: {agent: agent_3, tick: 139}
  task_2: {agent: agent_2, tick: 165}
  task_3: {agent: agent_4, tick: 213}
  task_4: {agent: agent_4, tick: 78}
  task_5: {agent: agent_0, tick: 107}
  task_6: {agent: agent_5, tick: 70}
  task_7: {agent: agent_1, tick: 199}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_7, tick: 248}
  task_10: {agent: agent_6, tick: 138}
  task_11: {agent: agent_7, tick: 176}
  task_12: {agent: agent_6, tick: 69}
  task_13: {agent: agent_1, tick: 127}
  task_14: {agent: agent_6, tick: 208}
  task_15: {agent: agent_7, tick: 97}
  task_16: {agent: agent_5, tick: 248}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_7, tick: 295}
  task_19: {agent: agent_8, tick: 215}
  task_20: {agent: agent_9, tick: 231}
  task_21: {agent: agent_3, tick: 295}
  task_22: {agent: agent_5, tick: 201}
  task_23: {agent: agent_5, tick: 373}
  task_24: {agent: agent_8, tick: 144}
  task_25: {agent: agent_6, tick: 172}
  task_26: {agent: agent_4, tick: 290}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_4, tick: 132}
  task_30: {agent: agent_9, tick: 149}
  task_31: {agent: agent_7, tick: 157}
  task_32: {agent: agent_2, tick: 141}
  task_33: {agent: agent_3, tick: 237}
  task_34: {agent: agent_5, tick: 285}
  task_35: {agent: agent_6, tick: 291}
  task_36: {agent: agent_5, tick: 123}
  task_37: {agent: agent_1, tick: 75}
  task_38: {agent: agent_1, tick: 340}
  task_39: {agent: agent_9, tick: 350}
  task_40: {agent: agent_6, tick: 237}
  task_41: {agent: agent_5, tick: 341}
  task_42: {agent: agent_9, tick: 282}
  task_43: {agent: agent_8, tick: 88}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 276}
  task_46: {agent: agent_3, tick: 188}
  task_47: {agent: agent_0, tick: 64}
  task_48: {agent: agent_0, tick: 181}
  task_49: {agent: agent_7, tick: 210}
wall_time_s: 0.090633673
