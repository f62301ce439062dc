mission: problem_1
approach: planner
seed: 111002
makespan_ticks: 402
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 85, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 62}
  task_1: {agent: agent_5, tick: 177}
  task_2: {agent: agent_9, tick: 303}
  task_3: {agent: agent_1, tick: 396}
  task_4: {agent: agent_4, tick: 251}
  task_5: {agent: agent_6, tick: 317}
  task_6: {agent: agent_2, tick: 263}
  task_7: {agent: agent_1, tick: 210}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 62}
  task_10: {agent: agent_3, tick: 216}
  task_11: {agent: agent_8, tick: 311}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_1, tick: 263}
  task_14: {agent: agent_3, tick: 72}
  task_15: {agent: agent_7, tick: 370}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_9, tick: 389}
  task_18: {agent: agent_8, tick: 388}
  task_19: {agent: agent_7, tick: 216}
  task_20: {agent: agent_9, tick: 252}
  task_21: {agent: agent_6, tick: 252}
  task_22: {agent: agent_3, tick: 194}
  task_23: {agent: agent_3, tick: 386}
  task_24: {agent: agent_7, tick: 274}
  task_25: {agent: agent_8, tick: 230}
  task_26: {agent: agent_4, tick: 332}
  task_27: {agent: agent_2, tick: 401}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_6, tick: 185}
  task_30: {agent: agent_9, tick: 287}
  task_31: {agent: agent_3, tick: 358}
  task_32: {agent: agent_6, tick: 69}
  task_33: {agent: agent_5, tick: 372}
  task_34: {agent: agent_2, tick: 346}
  task_35: {agent: agent_2, tick: 228}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 220}
  task_38: {agent: agent_6, tick: 373}
  task_39: {agent: agent_2, tick: 174}
  task_40: {agent: agent_2, tick: 294}
  task_41: {agent: agent_3, tick: 327}
  task_42: {agent: agent_9, tick: 179}
  task_43: {agent: agent_5, tick: 256}
  task_44: {agent: agent_5, tick: 305}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_6, tick: 276}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 395}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.173955829
