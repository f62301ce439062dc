mission: problem_1
approach: planner
seed: 113020
makespan_ticks: 637
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 76, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 201, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 427, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 380}
  task_1: {agent: agent_3, tick: 500}
  task_2: {agent: agent_0, tick: 194}
  task_3: {agent: agent_0, tick: 401}
  task_4: {agent: agent_1, tick: 385}
  task_5: {agent: agent_4, tick: 624}
  task_6: {agent: agent_5, tick: 509}
  task_7: {agent: agent_5, tick: 345}
  task_8: {agent: agent_3, tick: 552}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_5, tick: 193}
  task_11: {agent: agent_8, tick: 76}
  task_12: {agent: agent_5, tick: 66}
  task_13: {agent: agent_5, tick: 563}
  task_14: {agent: agent_6, tick: 555}
  task_15: {agent: agent_7, tick: 559}
  task_16: {agent: agent_7, tick: 322}
  task_17: {agent: agent_9, tick: 546}
  task_18: {agent: agent_3, tick: 379}
  task_19: {agent: agent_3, tick: 635}
  task_20: {agent: agent_0, tick: 565}
  task_21: {agent: agent_3, tick: 198}
  task_22: {agent: agent_2, tick: 185}
  task_23: {agent: agent_1, tick: 300}
  task_24: {agent: agent_5, tick: 412}
  task_25: {agent: agent_6, tick: 584}
  task_26: {agent: agent_0, tick: 636}
  task_27: {agent: agent_6, tick: 338}
  task_28: {agent: agent_1, tick: 362}
  task_29: {agent: agent_1, tick: 151}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_6, tick: 413}
  task_32: {agent: agent_0, tick: 325}
  task_33: {agent: agent_3, tick: 335}
  task_34: {agent: agent_6, tick: 282}
  task_35: {agent: agent_5, tick: 374}
  task_36: {agent: agent_0, tick: 73}
  task_37: {agent: agent_5, tick: 622}
  task_38: {agent: agent_4, tick: 336}
  task_39: {agent: agent_9, tick: 352}
  task_40: {agent: agent_0, tick: 141}
  task_41: {agent: agent_6, tick: 382}
  task_42: {agent: agent_9, tick: 66}
  task_43: {agent: agent_7, tick: 423}
  task_44: {agent: agent_7, tick: 592}
  task_45: {agent: agent_7, tick: 167}
  task_46: {agent: agent_3, tick: 287}
  task_47: {agent: agent_9, tick: 172}
  task_48: {agent: agent_4, tick: 585}
  task_49: {agent: agent_7, tick: 634}
wall_time_s: 0.334073034
