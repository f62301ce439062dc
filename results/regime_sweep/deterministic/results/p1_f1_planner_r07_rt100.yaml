mission: problem_1
approach: planner
seed: 111007
makespan_ticks: 451
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 81, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 235}
  task_1: {agent: agent_4, tick: 404}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_1, tick: 241}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_0, tick: 206}
  task_6: {agent: agent_5, tick: 265}
  task_7: {agent: agent_1, tick: 346}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_6, tick: 336}
  task_10: {agent: agent_2, tick: 450}
  task_11: {agent: agent_7, tick: 370}
  task_12: {agent: agent_5, tick: 327}
  task_13: {agent: agent_1, tick: 447}
  task_14: {agent: agent_8, tick: 450}
  task_15: {agent: agent_3, tick: 315}
  task_16: {agent: agent_7, tick: 445}
  task_17: {agent: agent_2, tick: 303}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_8, tick: 248}
  task_20: {agent: agent_0, tick: 358}
  task_21: {agent: agent_6, tick: 256}
  task_22: {agent: agent_2, tick: 429}
  task_23: {agent: agent_2, tick: 264}
  task_24: {agent: agent_7, tick: 217}
  task_25: {agent: agent_8, tick: 413}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_3, tick: 367}
  task_29: {agent: agent_6, tick: 296}
  task_30: {agent: agent_0, tick: 443}
  task_31: {agent: agent_7, tick: 402}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 446}
  task_34: {agent: agent_3, tick: 202}
  task_35: {agent: agent_5, tick: 230}
  task_36: {agent: agent_1, tick: 399}
  task_37: {agent: agent_6, tick: 446}
  task_38: {agent: agent_4, tick: 374}
  task_39: {agent: agent_0, tick: 277}
  task_40: {agent: agent_6, tick: 397}
  task_41: {agent: agent_3, tick: 433}
  task_42: {agent: agent_0, tick: 408}
  task_43: {agent: agent_8, tick: 338}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 280}
  task_46: {agent: agent_5, tick: 397}
  task_47: {agent: agent_6, tick: 207}
  task_48: {agent: agent_4, tick: 310}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.246245877
