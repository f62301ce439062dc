mission: problem_1
approach: planner
seed: 112005
makespan_ticks: 399
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 68, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 262, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 248}
  task_1: {agent: agent_2, tick: 90}
  task_2: {agent: agent_6, tick: 371}
  task_3: {agent: agent_6, tick: 204}
  task_4: {agent: agent_6, tick: 241}
  task_5: {agent: agent_1, tick: 296}
  task_6: {agent: agent_2, tick: 152}
  task_7: {agent: agent_1, tick: 164}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 184}
  task_10: {agent: agent_5, tick: 397}
  task_11: {agent: agent_5, tick: 213}
  task_12: {agent: agent_2, tick: 232}
  task_13: {agent: agent_5, tick: 326}
  task_14: {agent: agent_7, tick: 99}
  task_15: {agent: agent_6, tick: 351}
  task_16: {agent: agent_5, tick: 263}
  task_17: {agent: agent_9, tick: 348}
  task_18: {agent: agent_5, tick: 133}
  task_19: {agent: agent_7, tick: 395}
  task_20: {agent: agent_9, tick: 129}
  task_21: {agent: agent_2, tick: 398}
  task_22: {agent: agent_3, tick: 393}
  task_23: {agent: agent_3, tick: 235}
  task_24: {agent: agent_7, tick: 324}
  task_25: {agent: agent_5, tick: 365}
  task_26: {agent: agent_1, tick: 375}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_5, tick: 154}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_3, tick: 207}
  task_32: {agent: agent_2, tick: 328}
  task_33: {agent: agent_6, tick: 123}
  task_34: {agent: agent_3, tick: 159}
  task_35: {agent: agent_2, tick: 181}
  task_36: {agent: agent_4, tick: 143}
  task_37: {agent: agent_4, tick: 194}
  task_38: {agent: agent_4, tick: 394}
  task_39: {agent: agent_9, tick: 184}
  task_40: {agent: agent_9, tick: 262}
  task_41: {agent: agent_3, tick: 117}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_8, tick: 124}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_7, tick: 203}
  task_46: {agent: agent_6, tick: 38}
  task_47: {agent: agent_6, tick: 64}
  task_48: {agent: agent_4, tick: 330}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.321344941
