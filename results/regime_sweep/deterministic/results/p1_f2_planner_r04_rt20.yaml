mission: problem_1
approach: planner
seed: 112004
makespan_ticks: 444
tick_s: 1.0
failures:
  - {agent: agent_1, tick: 78, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 192, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 147}
  task_1: {agent: agent_6, tick: 68}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_0, tick: 436}
  task_4: {agent: agent_0, tick: 36}
  task_5: {agent: agent_4, tick: 175}
  task_6: {agent: agent_2, tick: 340}
  task_7: {agent: agent_0, tick: 266}
  task_8: {agent: agent_6, tick: 141}
  task_9: {agent: agent_5, tick: 157}
  task_10: {agent: agent_3, tick: 331}
  task_11: {agent: agent_5, tick: 381}
  task_12: {agent: agent_3, tick: 443}
  task_13: {agent: agent_0, tick: 175}
  task_14: {agent: agent_7, tick: 142}
  task_15: {agent: agent_8, tick: 436}
  task_16: {agent: agent_7, tick: 71}
  task_17: {agent: agent_9, tick: 261}
  task_18: {agent: agent_7, tick: 321}
  task_19: {agent: agent_8, tick: 320}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_2, tick: 254}
  task_22: {agent: agent_3, tick: 309}
  task_23: {agent: agent_5, tick: 441}
  task_24: {agent: agent_8, tick: 248}
  task_25: {agent: agent_7, tick: 171}
  task_26: {agent: agent_4, tick: 332}
  task_27: {agent: agent_3, tick: 182}
  task_28: {agent: agent_4, tick: 409}
  task_29: {agent: agent_5, tick: 322}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_5, tick: 413}
  task_32: {agent: agent_0, tick: 359}
  task_33: {agent: agent_5, tick: 289}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_3, tick: 392}
  task_36: {agent: agent_2, tick: 434}
  task_37: {agent: agent_2, tick: 394}
  task_38: {agent: agent_4, tick: 145}
  task_39: {agent: agent_9, tick: 392}
  task_40: {agent: agent_0, tick: 128}
  task_41: {agent: agent_3, tick: 133}
  task_42: {agent: agent_9, tick: 132}
  task_43: {agent: agent_8, tick: 167}
  task_44: {agent: agent_8, tick: 67}
  task_45: {agent: agent_7, tick: 443}
  task_46: {agent: agent_7, tick: 365}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 270}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.755542608
