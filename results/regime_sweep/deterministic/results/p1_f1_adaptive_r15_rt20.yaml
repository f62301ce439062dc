mission: problem_1
approach: adaptive
seed: 111015
makespan_ticks: 378
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 85, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 322}
  task_1: {agent: agent_5, tick: 250}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_4, tick: 348}
  task_4: {agent: agent_1, tick: 373}
  task_5: {agent: agent_0, tick: 270}
  task_6: {agent: agent_6, tick: 290}
  task_7: {agent: agent_0, tick: 191}
  task_8: {agent: agent_5, tick: 228}
  task_9: {agent: agent_3, tick: 152}
  task_10: {agent: agent_5, tick: 374}
  task_11: {agent: agent_3, tick: 81}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_8, tick: 290}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_3, tick: 369}
  task_17: {agent: agent_9, tick: 322}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_8, tick: 217}
  task_20: {agent: agent_0, tick: 74}
  task_21: {agent: agent_6, tick: 194}
  task_22: {agent: agent_6, tick: 369}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_5, tick: 318}
  task_25: {agent: agent_8, tick: 320}
  task_26: {agent: agent_5, tick: 172}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 166}
  task_29: {agent: agent_1, tick: 330}
  task_30: {agent: agent_6, tick: 240}
  task_31: {agent: agent_3, tick: 284}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 135}
  task_34: {agent: agent_3, tick: 235}
  task_35: {agent: agent_2, tick: 84}
  task_36: {agent: agent_1, tick: 143}
  task_37: {agent: agent_4, tick: 233}
  task_38: {agent: agent_1, tick: 265}
  task_39: {agent: agent_0, tick: 377}
  task_40: {agent: agent_9, tick: 377}
  task_41: {agent: agent_3, tick: 328}
  task_42: {agent: agent_9, tick: 161}
  task_43: {agent: agent_7, tick: 311}
  task_44: {agent: agent_7, tick: 232}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_7, tick: 170}
  task_47: {agent: agent_9, tick: 210}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_7, tick: 369}
wall_time_s: 0.203737199
