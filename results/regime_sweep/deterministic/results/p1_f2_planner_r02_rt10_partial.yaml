mission: problem_1
approach: planner
seed: 112002
makespan_ticks: 375
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 114, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_3, tick: 250, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 109}
  task_1: {agent: agent_4, tick: 143}
  task_2: {agent: agent_9, tick: 53}
  task_3: {agent: agent_0, tick: 319}
  task_4: {agent: agent_4, tick: 78}
  task_5: {agent: agent_0, tick: 105}
  task_6: {agent: agent_6, tick: 282}
  task_7: {agent: agent_2, tick: 365}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_5, tick: 331}
  task_11: {agent: agent_3, tick: 101}
  task_12: {agent: agent_6, tick: 189}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_5, tick: 368}
  task_15: {agent: agent_7, tick: 220}
  task_16: {agent: agent_3, tick: 373}
  task_17: {agent: agent_2, tick: 242}
  task_18: {agent: agent_8, tick: 82}
  task_19: {agent: agent_8, tick: 310}
  task_20: {agent: agent_0, tick: 196}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_5, tick: 309}
  task_23: {agent: agent_3, tick: 78}
  task_24: {agent: agent_8, tick: 197}
  task_25: {agent: agent_3, tick: 330}
  task_26: {agent: agent_4, tick: 315}
  task_27: {agent: agent_6, tick: 374}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_4, tick: 204}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_3, tick: 204}
  task_32: {agent: agent_9, tick: 114}
  task_33: {agent: agent_5, tick: 108}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 223}
  task_36: {agent: agent_1, tick: 359}
  task_37: {agent: agent_1, tick: 319}
  task_38: {agent: agent_0, tick: 76}
  task_39: {agent: agent_9, tick: 215}
  task_40: {agent: agent_9, tick: 367}
  task_41: {agent: agent_3, tick: 173}
  task_42: {agent: agent_9, tick: 296}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_6, tick: 99}
  task_45: {agent: agent_8, tick: 371}
  task_46: {agent: agent_6, tick: 38}
  task_47: {agent: agent_0, tick: 359}
  task_48: {agent: agent_1, tick: 222}
  task_49: {agent: agent_7, tick: 280}
wall_time_s: 1.022105196
