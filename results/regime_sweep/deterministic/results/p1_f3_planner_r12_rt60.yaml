mission: problem_1
approach: planner
seed: 113012
makespan_ticks: 638
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 131, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 318, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_7, tick: 444, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 122}
  task_1: {agent: agent_0, tick: 444}
  task_2: {agent: agent_2, tick: 278}
  task_3: {agent: agent_1, tick: 298}
  task_4: {agent: agent_1, tick: 208}
  task_5: {agent: agent_0, tick: 241}
  task_6: {agent: agent_3, tick: 282}
  task_7: {agent: agent_5, tick: 242}
  task_8: {agent: agent_2, tick: 242}
  task_9: {agent: agent_7, tick: 281}
  task_10: {agent: agent_5, tick: 96}
  task_11: {agent: agent_7, tick: 230}
  task_12: {agent: agent_3, tick: 412}
  task_13: {agent: agent_4, tick: 71}
  task_14: {agent: agent_3, tick: 92}
  task_15: {agent: agent_7, tick: 97}
  task_16: {agent: agent_5, tick: 295}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_7, tick: 405}
  task_19: {agent: agent_8, tick: 241}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_3, tick: 564}
  task_22: {agent: agent_6, tick: 427}
  task_23: {agent: agent_6, tick: 80}
  task_24: {agent: agent_3, tick: 229}
  task_25: {agent: agent_5, tick: 619}
  task_26: {agent: agent_0, tick: 566}
  task_27: {agent: agent_5, tick: 418}
  task_28: {agent: agent_1, tick: 127}
  task_29: {agent: agent_1, tick: 394}
  task_30: {agent: agent_9, tick: 267}
  task_31: {agent: agent_8, tick: 526}
  task_32: {agent: agent_9, tick: 238}
  task_33: {agent: agent_3, tick: 637}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_3, tick: 248}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_6, tick: 271}
  task_38: {agent: agent_0, tick: 297}
  task_39: {agent: agent_9, tick: 533}
  task_40: {agent: agent_6, tick: 288}
  task_41: {agent: agent_5, tick: 539}
  task_42: {agent: agent_0, tick: 421}
  task_43: {agent: agent_8, tick: 626}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_6, tick: 585}
  task_46: {agent: agent_3, tick: 589}
  task_47: {agent: agent_0, tick: 122}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.307714201
