mission: problem_1
approach: planner
seed: 111005
makespan_ticks: 331
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 110, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 260}
  task_1: {agent: agent_1, tick: 136}
  task_2: {agent: agent_9, tick: 327}
  task_3: {agent: agent_1, tick: 220}
  task_4: {agent: agent_1, tick: 256}
  task_5: {agent: agent_0, tick: 160}
  task_6: {agent: agent_2, tick: 94}
  task_7: {agent: agent_2, tick: 71}
  task_8: {agent: agent_6, tick: 246}
  task_9: {agent: agent_8, tick: 76}
  task_10: {agent: agent_5, tick: 327}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_2, tick: 330}
  task_13: {agent: agent_5, tick: 216}
  task_14: {agent: agent_5, tick: 246}
  task_15: {agent: agent_7, tick: 207}
  task_16: {agent: agent_8, tick: 324}
  task_17: {agent: agent_9, tick: 149}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_7, tick: 314}
  task_20: {agent: agent_9, tick: 287}
  task_21: {agent: agent_6, tick: 326}
  task_22: {agent: agent_5, tick: 305}
  task_23: {agent: agent_4, tick: 95}
  task_24: {agent: agent_5, tick: 151}
  task_25: {agent: agent_8, tick: 282}
  task_26: {agent: agent_4, tick: 326}
  task_27: {agent: agent_2, tick: 199}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_4, tick: 168}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_8, tick: 201}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 102}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 278}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_1, tick: 320}
  task_38: {agent: agent_0, tick: 215}
  task_39: {agent: agent_0, tick: 314}
  task_40: {agent: agent_2, tick: 128}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_0, tick: 78}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_7, tick: 136}
  task_45: {agent: agent_5, tick: 58}
  task_46: {agent: agent_6, tick: 162}
  task_47: {agent: agent_6, tick: 142}
  task_48: {agent: agent_4, tick: 263}
  task_49: {agent: agent_8, tick: 157}
wall_time_s: 0.172202803
