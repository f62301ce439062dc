mission: problem_1
approach: planner
seed: 113012
makespan_ticks: 599
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 131, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_2, tick: 320, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 391, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 122}
  task_1: {agent: agent_5, tick: 224}
  task_2: {agent: agent_0, tick: 472}
  task_3: {agent: agent_0, tick: 555}
  task_4: {agent: agent_1, tick: 188}
  task_5: {agent: agent_1, tick: 311}
  task_6: {agent: agent_3, tick: 596}
  task_7: {agent: agent_4, tick: 498}
  task_8: {agent: agent_6, tick: 554}
  task_9: {agent: agent_5, tick: 472}
  task_10: {agent: agent_5, tick: 96}
  task_11: {agent: agent_7, tick: 471}
  task_12: {agent: agent_2, tick: 219}
  task_13: {agent: agent_4, tick: 71}
  task_14: {agent: agent_3, tick: 92}
  task_15: {agent: agent_7, tick: 97}
  task_16: {agent: agent_7, tick: 196}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_7, tick: 588}
  task_19: {agent: agent_8, tick: 221}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_6, tick: 473}
  task_22: {agent: agent_3, tick: 257}
  task_23: {agent: agent_6, tick: 80}
  task_24: {agent: agent_8, tick: 279}
  task_25: {agent: agent_7, tick: 243}
  task_26: {agent: agent_4, tick: 262}
  task_27: {agent: agent_3, tick: 470}
  task_28: {agent: agent_1, tick: 127}
  task_29: {agent: agent_0, tick: 203}
  task_30: {agent: agent_2, tick: 257}
  task_31: {agent: agent_7, tick: 503}
  task_32: {agent: agent_0, tick: 273}
  task_33: {agent: agent_5, tick: 299}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 598}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_2, tick: 523}
  task_38: {agent: agent_1, tick: 281}
  task_39: {agent: agent_9, tick: 262}
  task_40: {agent: agent_6, tick: 215}
  task_41: {agent: agent_3, tick: 515}
  task_42: {agent: agent_9, tick: 465}
  task_43: {agent: agent_8, tick: 482}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 553}
  task_46: {agent: agent_5, tick: 533}
  task_47: {agent: agent_0, tick: 122}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.331196344
