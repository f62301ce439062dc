mission: problem_1
approach: planner
seed: 111001
makespan_ticks: 399
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 116, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 109}
  task_1: {agent: agent_4, tick: 77}
  task_2: {agent: agent_9, tick: 182}
  task_3: {agent: agent_1, tick: 291}
  task_4: {agent: agent_0, tick: 325}
  task_5: {agent: agent_1, tick: 396}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_6, tick: 206}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 273}
  task_10: {agent: agent_2, tick: 389}
  task_11: {agent: agent_8, tick: 313}
  task_12: {agent: agent_6, tick: 398}
  task_13: {agent: agent_6, tick: 259}
  task_14: {agent: agent_8, tick: 396}
  task_15: {agent: agent_7, tick: 97}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_8, tick: 233}
  task_19: {agent: agent_7, tick: 281}
  task_20: {agent: agent_0, tick: 74}
  task_21: {agent: agent_2, tick: 226}
  task_22: {agent: agent_2, tick: 367}
  task_23: {agent: agent_4, tick: 377}
  task_24: {agent: agent_6, tick: 347}
  task_25: {agent: agent_7, tick: 360}
  task_26: {agent: agent_4, tick: 235}
  task_27: {agent: agent_3, tick: 113}
  task_28: {agent: agent_0, tick: 243}
  task_29: {agent: agent_5, tick: 333}
  task_30: {agent: agent_9, tick: 198}
  task_31: {agent: agent_3, tick: 384}
  task_32: {agent: agent_0, tick: 389}
  task_33: {agent: agent_5, tick: 381}
  task_34: {agent: agent_3, tick: 58}
  task_35: {agent: agent_6, tick: 309}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 314}
  task_38: {agent: agent_1, tick: 366}
  task_39: {agent: agent_9, tick: 392}
  task_40: {agent: agent_0, tick: 283}
  task_41: {agent: agent_5, tick: 251}
  task_42: {agent: agent_9, tick: 324}
  task_43: {agent: agent_8, tick: 112}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_3, tick: 276}
  task_46: {agent: agent_5, tick: 39}
  task_47: {agent: agent_9, tick: 264}
  task_48: {agent: agent_1, tick: 212}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.219764518
