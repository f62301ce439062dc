mission: problem_1
approach: planner
seed: 111001
makespan_ticks: 434
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 116, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 109}
  task_1: {agent: agent_4, tick: 77}
  task_2: {agent: agent_9, tick: 202}
  task_3: {agent: agent_4, tick: 422}
  task_4: {agent: agent_4, tick: 331}
  task_5: {agent: agent_4, tick: 197}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_1, tick: 268}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_7, tick: 197}
  task_10: {agent: agent_6, tick: 362}
  task_11: {agent: agent_5, tick: 433}
  task_12: {agent: agent_6, tick: 292}
  task_13: {agent: agent_5, tick: 315}
  task_14: {agent: agent_7, tick: 396}
  task_15: {agent: agent_7, tick: 97}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_8, tick: 337}
  task_19: {agent: agent_7, tick: 323}
  task_20: {agent: agent_0, tick: 74}
  task_21: {agent: agent_2, tick: 430}
  task_22: {agent: agent_6, tick: 422}
  task_23: {agent: agent_0, tick: 430}
  task_24: {agent: agent_5, tick: 251}
  task_25: {agent: agent_7, tick: 425}
  task_26: {agent: agent_1, tick: 428}
  task_27: {agent: agent_3, tick: 113}
  task_28: {agent: agent_2, tick: 285}
  task_29: {agent: agent_0, tick: 364}
  task_30: {agent: agent_2, tick: 220}
  task_31: {agent: agent_8, tick: 251}
  task_32: {agent: agent_9, tick: 264}
  task_33: {agent: agent_2, tick: 372}
  task_34: {agent: agent_3, tick: 58}
  task_35: {agent: agent_5, tick: 213}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 300}
  task_38: {agent: agent_0, tick: 269}
  task_39: {agent: agent_9, tick: 356}
  task_40: {agent: agent_6, tick: 206}
  task_41: {agent: agent_5, tick: 406}
  task_42: {agent: agent_0, tick: 210}
  task_43: {agent: agent_8, tick: 112}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 427}
  task_46: {agent: agent_5, tick: 39}
  task_47: {agent: agent_0, tick: 321}
  task_48: {agent: agent_1, tick: 366}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.188216396
