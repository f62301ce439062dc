mission: problem_1
approach: planner
seed: 113002
makespan_ticks: 515
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 93, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_0, tick: 190, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_2, tick: 299, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 502}
  task_1: {agent: agent_0, tick: 27}
  task_2: {agent: agent_9, tick: 121}
  task_3: {agent: agent_1, tick: 265}
  task_4: {agent: agent_4, tick: 38}
  task_5: {agent: agent_5, tick: 470}
  task_6: {agent: agent_5, tick: 93}
  task_7: {agent: agent_1, tick: 148}
  task_8: {agent: agent_2, tick: 238}
  task_9: {agent: agent_8, tick: 161}
  task_10: {agent: agent_6, tick: 325}
  task_11: {agent: agent_3, tick: 40}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_3, tick: 265}
  task_14: {agent: agent_7, tick: 482}
  task_15: {agent: agent_7, tick: 299}
  task_16: {agent: agent_6, tick: 265}
  task_17: {agent: agent_9, tick: 268}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_7, tick: 409}
  task_20: {agent: agent_0, tick: 260}
  task_21: {agent: agent_5, tick: 366}
  task_22: {agent: agent_6, tick: 385}
  task_23: {agent: agent_5, tick: 174}
  task_24: {agent: agent_8, tick: 268}
  task_25: {agent: agent_3, tick: 368}
  task_26: {agent: agent_1, tick: 444}
  task_27: {agent: agent_6, tick: 514}
  task_28: {agent: agent_1, tick: 347}
  task_29: {agent: agent_2, tick: 386}
  task_30: {agent: agent_2, tick: 138}
  task_31: {agent: agent_8, tick: 472}
  task_32: {agent: agent_9, tick: 182}
  task_33: {agent: agent_5, tick: 412}
  task_34: {agent: agent_6, tick: 459}
  task_35: {agent: agent_5, tick: 59}
  task_36: {agent: agent_4, tick: 384}
  task_37: {agent: agent_4, tick: 177}
  task_38: {agent: agent_0, tick: 157}
  task_39: {agent: agent_6, tick: 155}
  task_40: {agent: agent_9, tick: 358}
  task_41: {agent: agent_5, tick: 239}
  task_42: {agent: agent_6, tick: 42}
  task_43: {agent: agent_7, tick: 149}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 364}
  task_46: {agent: agent_3, tick: 137}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 90}
  task_49: {agent: agent_8, tick: 122}
wall_time_s: 0.339034752
