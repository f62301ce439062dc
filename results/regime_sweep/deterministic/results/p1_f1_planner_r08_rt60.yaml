mission: problem_1
approach: planner
seed: 111008
makespan_ticks: 457
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 109, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 417}
  task_1: {agent: agent_0, tick: 366}
  task_2: {agent: agent_0, tick: 329}
  task_3: {agent: agent_0, tick: 247}
  task_4: {agent: agent_5, tick: 40}
  task_5: {agent: agent_0, tick: 455}
  task_6: {agent: agent_2, tick: 321}
  task_7: {agent: agent_3, tick: 447}
  task_8: {agent: agent_6, tick: 453}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_3, tick: 69}
  task_11: {agent: agent_8, tick: 367}
  task_12: {agent: agent_6, tick: 282}
  task_13: {agent: agent_1, tick: 454}
  task_14: {agent: agent_8, tick: 450}
  task_15: {agent: agent_7, tick: 379}
  task_16: {agent: agent_3, tick: 221}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_5, tick: 302}
  task_19: {agent: agent_7, tick: 110}
  task_20: {agent: agent_9, tick: 313}
  task_21: {agent: agent_2, tick: 426}
  task_22: {agent: agent_3, tick: 309}
  task_23: {agent: agent_5, tick: 368}
  task_24: {agent: agent_3, tick: 384}
  task_25: {agent: agent_7, tick: 248}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_2, tick: 208}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_0, tick: 284}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_6, tick: 104}
  task_32: {agent: agent_9, tick: 440}
  task_33: {agent: agent_5, tick: 258}
  task_34: {agent: agent_2, tick: 88}
  task_35: {agent: agent_6, tick: 316}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_2, tick: 281}
  task_38: {agent: agent_1, tick: 348}
  task_39: {agent: agent_6, tick: 382}
  task_40: {agent: agent_9, tick: 196}
  task_41: {agent: agent_5, tick: 423}
  task_42: {agent: agent_9, tick: 364}
  task_43: {agent: agent_5, tick: 108}
  task_44: {agent: agent_7, tick: 412}
  task_45: {agent: agent_8, tick: 200}
  task_46: {agent: agent_8, tick: 264}
  task_47: {agent: agent_2, tick: 456}
  task_48: {agent: agent_1, tick: 284}
  task_49: {agent: agent_8, tick: 344}
wall_time_s: 0.216483996
