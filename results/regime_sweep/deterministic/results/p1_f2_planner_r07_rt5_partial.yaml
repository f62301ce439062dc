mission: problem_1
approach: planner
seed: 112007
makespan_ticks: 437
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 188, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_6, tick: 276, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 228}
  task_1: {agent: agent_0, tick: 116}
  task_2: {agent: agent_9, tick: 377}
  task_3: {agent: agent_2, tick: 177}
  task_4: {agent: agent_2, tick: 29}
  task_5: {agent: agent_1, tick: 231}
  task_6: {agent: agent_5, tick: 134}
  task_7: {agent: agent_4, tick: 171}
  task_8: {agent: agent_6, tick: 122}
  task_9: {agent: agent_3, tick: 142}
  task_10: {agent: agent_3, tick: 436}
  task_11: {agent: agent_6, tick: 421}
  task_12: {agent: agent_5, tick: 66}
  task_13: {agent: agent_4, tick: 98}
  task_14: {agent: agent_7, tick: 320}
  task_15: {agent: agent_8, tick: 112}
  task_16: {agent: agent_8, tick: 218}
  task_17: {agent: agent_9, tick: 139}
  task_18: {agent: agent_3, tick: 189}
  task_19: {agent: agent_7, tick: 243}
  task_20: {agent: agent_9, tick: 337}
  task_21: {agent: agent_3, tick: 323}
  task_22: {agent: agent_2, tick: 330}
  task_23: {agent: agent_5, tick: 218}
  task_24: {agent: agent_7, tick: 133}
  task_25: {agent: agent_7, tick: 349}
  task_26: {agent: agent_1, tick: 126}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_1, tick: 358}
  task_29: {agent: agent_6, tick: 362}
  task_30: {agent: agent_9, tick: 207}
  task_31: {agent: agent_8, tick: 172}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_3, tick: 239}
  task_34: {agent: agent_6, tick: 249}
  task_35: {agent: agent_5, tick: 100}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_4, tick: 241}
  task_38: {agent: agent_0, tick: 179}
  task_39: {agent: agent_0, tick: 69}
  task_40: {agent: agent_6, tick: 183}
  task_41: {agent: agent_2, tick: 432}
  task_42: {agent: agent_0, tick: 315}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_8, tick: 41}
  task_45: {agent: agent_6, tick: 63}
  task_46: {agent: agent_8, tick: 337}
  task_47: {agent: agent_2, tick: 100}
  task_48: {agent: agent_1, tick: 189}
  task_49: {agent: agent_3, tick: 103}
wall_time_s: 0.815466906
