mission: problem_1
approach: planner
seed: 112027
makespan_ticks: 424
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 96, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_7, tick: 319, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 271}
  task_1: {agent: agent_1, tick: 157}
  task_2: {agent: agent_0, tick: 152}
  task_3: {agent: agent_4, tick: 280}
  task_4: {agent: agent_0, tick: 167}
  task_5: {agent: agent_2, tick: 310}
  task_6: {agent: agent_5, tick: 146}
  task_7: {agent: agent_4, tick: 166}
  task_8: {agent: agent_6, tick: 64}
  task_9: {agent: agent_7, tick: 59}
  task_10: {agent: agent_5, tick: 270}
  task_11: {agent: agent_3, tick: 93}
  task_12: {agent: agent_2, tick: 211}
  task_13: {agent: agent_5, tick: 200}
  task_14: {agent: agent_6, tick: 231}
  task_15: {agent: agent_3, tick: 203}
  task_16: {agent: agent_6, tick: 270}
  task_17: {agent: agent_0, tick: 319}
  task_18: {agent: agent_3, tick: 263}
  task_19: {agent: agent_7, tick: 251}
  task_20: {agent: agent_9, tick: 299}
  task_21: {agent: agent_2, tick: 86}
  task_22: {agent: agent_6, tick: 202}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 309}
  task_25: {agent: agent_5, tick: 239}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_6, tick: 378}
  task_28: {agent: agent_1, tick: 241}
  task_29: {agent: agent_0, tick: 409}
  task_30: {agent: agent_0, tick: 189}
  task_31: {agent: agent_3, tick: 75}
  task_32: {agent: agent_9, tick: 163}
  task_33: {agent: agent_3, tick: 310}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 396}
  task_36: {agent: agent_4, tick: 392}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 386}
  task_39: {agent: agent_9, tick: 372}
  task_40: {agent: agent_0, tick: 236}
  task_41: {agent: agent_6, tick: 423}
  task_42: {agent: agent_9, tick: 227}
  task_43: {agent: agent_5, tick: 413}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 172}
  task_46: {agent: agent_8, tick: 73}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_3, tick: 402}
wall_time_s: 0.250538884
