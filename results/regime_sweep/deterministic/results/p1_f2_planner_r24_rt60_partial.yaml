mission: problem_1
approach: planner
seed: 112024
makespan_ticks: 479
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 83, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_3, tick: 246, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 398}
  task_1: {agent: agent_1, tick: 226}
  task_2: {agent: agent_0, tick: 392}
  task_3: {agent: agent_4, tick: 429}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_4, tick: 474}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_0, tick: 78}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_7, tick: 414}
  task_10: {agent: agent_3, tick: 78}
  task_11: {agent: agent_5, tick: 360}
  task_12: {agent: agent_2, tick: 478}
  task_13: {agent: agent_4, tick: 191}
  task_14: {agent: agent_3, tick: 447}
  task_15: {agent: agent_7, tick: 372}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_2, tick: 220}
  task_18: {agent: agent_8, tick: 455}
  task_19: {agent: agent_7, tick: 198}
  task_20: {agent: agent_0, tick: 232}
  task_21: {agent: agent_2, tick: 393}
  task_22: {agent: agent_3, tick: 196}
  task_23: {agent: agent_5, tick: 337}
  task_24: {agent: agent_3, tick: 384}
  task_25: {agent: agent_3, tick: 231}
  task_26: {agent: agent_1, tick: 476}
  task_27: {agent: agent_5, tick: 462}
  task_28: {agent: agent_0, tick: 454}
  task_29: {agent: agent_4, tick: 348}
  task_30: {agent: agent_9, tick: 340}
  task_31: {agent: agent_5, tick: 235}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 428}
  task_34: {agent: agent_6, tick: 243}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_6, tick: 193}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 353}
  task_39: {agent: agent_9, tick: 206}
  task_40: {agent: agent_2, tick: 75}
  task_41: {agent: agent_5, tick: 413}
  task_42: {agent: agent_0, tick: 356}
  task_43: {agent: agent_8, tick: 212}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 368}
  task_46: {agent: agent_7, tick: 474}
  task_47: {agent: agent_6, tick: 466}
  task_48: {agent: agent_1, tick: 206}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.267232445
