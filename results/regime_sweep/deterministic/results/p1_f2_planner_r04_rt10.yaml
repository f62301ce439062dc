mission: problem_1
approach: planner
seed: 112004
makespan_ticks: 424
tick_s: 1.0
failures:
  - {agent: agent_1, tick: 78, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 182, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 137}
  task_1: {agent: agent_6, tick: 68}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_0, tick: 416}
  task_4: {agent: agent_0, tick: 36}
  task_5: {agent: agent_4, tick: 165}
  task_6: {agent: agent_2, tick: 320}
  task_7: {agent: agent_0, tick: 246}
  task_8: {agent: agent_6, tick: 131}
  task_9: {agent: agent_5, tick: 147}
  task_10: {agent: agent_3, tick: 311}
  task_11: {agent: agent_5, tick: 361}
  task_12: {agent: agent_3, tick: 423}
  task_13: {agent: agent_0, tick: 165}
  task_14: {agent: agent_7, tick: 132}
  task_15: {agent: agent_8, tick: 416}
  task_16: {agent: agent_7, tick: 71}
  task_17: {agent: agent_9, tick: 241}
  task_18: {agent: agent_7, tick: 301}
  task_19: {agent: agent_8, tick: 300}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_2, tick: 234}
  task_22: {agent: agent_3, tick: 289}
  task_23: {agent: agent_5, tick: 421}
  task_24: {agent: agent_8, tick: 228}
  task_25: {agent: agent_7, tick: 161}
  task_26: {agent: agent_4, tick: 312}
  task_27: {agent: agent_3, tick: 172}
  task_28: {agent: agent_4, tick: 389}
  task_29: {agent: agent_5, tick: 302}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_5, tick: 393}
  task_32: {agent: agent_0, tick: 339}
  task_33: {agent: agent_5, tick: 269}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_3, tick: 372}
  task_36: {agent: agent_2, tick: 414}
  task_37: {agent: agent_2, tick: 374}
  task_38: {agent: agent_4, tick: 135}
  task_39: {agent: agent_9, tick: 372}
  task_40: {agent: agent_0, tick: 118}
  task_41: {agent: agent_3, tick: 123}
  task_42: {agent: agent_9, tick: 122}
  task_43: {agent: agent_8, tick: 157}
  task_44: {agent: agent_8, tick: 67}
  task_45: {agent: agent_7, tick: 423}
  task_46: {agent: agent_7, tick: 345}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 250}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.359803691
