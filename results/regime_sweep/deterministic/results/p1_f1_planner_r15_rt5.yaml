mission: problem_1
approach: planner
seed: 111015
makespan_ticks: 363
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 85, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 307}
  task_1: {agent: agent_5, tick: 235}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_4, tick: 333}
  task_4: {agent: agent_1, tick: 358}
  task_5: {agent: agent_0, tick: 255}
  task_6: {agent: agent_6, tick: 275}
  task_7: {agent: agent_0, tick: 176}
  task_8: {agent: agent_5, tick: 213}
  task_9: {agent: agent_3, tick: 137}
  task_10: {agent: agent_5, tick: 359}
  task_11: {agent: agent_3, tick: 81}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_8, tick: 275}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_3, tick: 354}
  task_17: {agent: agent_9, tick: 307}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_8, tick: 202}
  task_20: {agent: agent_0, tick: 74}
  task_21: {agent: agent_6, tick: 179}
  task_22: {agent: agent_6, tick: 354}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_5, tick: 303}
  task_25: {agent: agent_8, tick: 305}
  task_26: {agent: agent_5, tick: 157}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 151}
  task_29: {agent: agent_1, tick: 315}
  task_30: {agent: agent_6, tick: 225}
  task_31: {agent: agent_3, tick: 269}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 120}
  task_34: {agent: agent_3, tick: 220}
  task_35: {agent: agent_2, tick: 84}
  task_36: {agent: agent_1, tick: 128}
  task_37: {agent: agent_4, tick: 218}
  task_38: {agent: agent_1, tick: 250}
  task_39: {agent: agent_0, tick: 362}
  task_40: {agent: agent_9, tick: 362}
  task_41: {agent: agent_3, tick: 313}
  task_42: {agent: agent_9, tick: 146}
  task_43: {agent: agent_7, tick: 296}
  task_44: {agent: agent_7, tick: 217}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_7, tick: 155}
  task_47: {agent: agent_9, tick: 195}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_7, tick: 354}
wall_time_s: 0.209424432
