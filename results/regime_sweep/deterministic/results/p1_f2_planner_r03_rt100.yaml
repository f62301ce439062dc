mission: problem_1
approach: planner
seed: 112003
makespan_ticks: 634
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 87, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 278, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 239}
  task_1: {agent: agent_5, tick: 24}
  task_2: {agent: agent_2, tick: 38}
  task_3: {agent: agent_1, tick: 538}
  task_4: {agent: agent_0, tick: 530}
  task_5: {agent: agent_1, tick: 582}
  task_6: {agent: agent_2, tick: 412}
  task_7: {agent: agent_1, tick: 257}
  task_8: {agent: agent_5, tick: 75}
  task_9: {agent: agent_8, tick: 479}
  task_10: {agent: agent_3, tick: 561}
  task_11: {agent: agent_7, tick: 267}
  task_12: {agent: agent_2, tick: 493}
  task_13: {agent: agent_3, tick: 70}
  task_14: {agent: agent_8, tick: 604}
  task_15: {agent: agent_8, tick: 437}
  task_16: {agent: agent_8, tick: 553}
  task_17: {agent: agent_6, tick: 233}
  task_18: {agent: agent_5, tick: 557}
  task_19: {agent: agent_7, tick: 572}
  task_20: {agent: agent_9, tick: 268}
  task_21: {agent: agent_5, tick: 509}
  task_22: {agent: agent_3, tick: 621}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 501}
  task_25: {agent: agent_3, tick: 220}
  task_26: {agent: agent_5, tick: 267}
  task_27: {agent: agent_3, tick: 455}
  task_28: {agent: agent_1, tick: 435}
  task_29: {agent: agent_5, tick: 578}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_7, tick: 400}
  task_32: {agent: agent_0, tick: 507}
  task_33: {agent: agent_5, tick: 451}
  task_34: {agent: agent_3, tick: 399}
  task_35: {agent: agent_2, tick: 442}
  task_36: {agent: agent_3, tick: 512}
  task_37: {agent: agent_0, tick: 593}
  task_38: {agent: agent_0, tick: 245}
  task_39: {agent: agent_9, tick: 542}
  task_40: {agent: agent_0, tick: 611}
  task_41: {agent: agent_2, tick: 609}
  task_42: {agent: agent_0, tick: 431}
  task_43: {agent: agent_8, tick: 238}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 633}
  task_46: {agent: agent_7, tick: 83}
  task_47: {agent: agent_9, tick: 450}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.7150691
