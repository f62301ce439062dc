mission: problem_1
approach: planner
seed: 111007
makespan_ticks: 411
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 81, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 195}
  task_1: {agent: agent_4, tick: 364}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_1, tick: 201}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_0, tick: 166}
  task_6: {agent: agent_5, tick: 225}
  task_7: {agent: agent_1, tick: 306}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_6, tick: 296}
  task_10: {agent: agent_2, tick: 410}
  task_11: {agent: agent_7, tick: 330}
  task_12: {agent: agent_5, tick: 287}
  task_13: {agent: agent_1, tick: 407}
  task_14: {agent: agent_8, tick: 410}
  task_15: {agent: agent_3, tick: 275}
  task_16: {agent: agent_7, tick: 405}
  task_17: {agent: agent_2, tick: 263}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_8, tick: 208}
  task_20: {agent: agent_0, tick: 318}
  task_21: {agent: agent_6, tick: 216}
  task_22: {agent: agent_2, tick: 389}
  task_23: {agent: agent_2, tick: 224}
  task_24: {agent: agent_7, tick: 177}
  task_25: {agent: agent_8, tick: 373}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_3, tick: 327}
  task_29: {agent: agent_6, tick: 256}
  task_30: {agent: agent_0, tick: 403}
  task_31: {agent: agent_7, tick: 362}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 406}
  task_34: {agent: agent_3, tick: 162}
  task_35: {agent: agent_5, tick: 190}
  task_36: {agent: agent_1, tick: 359}
  task_37: {agent: agent_6, tick: 406}
  task_38: {agent: agent_4, tick: 334}
  task_39: {agent: agent_0, tick: 237}
  task_40: {agent: agent_6, tick: 357}
  task_41: {agent: agent_3, tick: 393}
  task_42: {agent: agent_0, tick: 368}
  task_43: {agent: agent_8, tick: 298}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 240}
  task_46: {agent: agent_5, tick: 357}
  task_47: {agent: agent_6, tick: 167}
  task_48: {agent: agent_4, tick: 270}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.172326476
