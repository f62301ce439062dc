mission: problem_1
approach: planner
seed: 113017
makespan_ticks: 467
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 146, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_0, tick: 247, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 374, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 219}
  task_1: {agent: agent_1, tick: 130}
  task_2: {agent: agent_9, tick: 195}
  task_3: {agent: agent_0, tick: 237}
  task_4: {agent: agent_5, tick: 466}
  task_5: {agent: agent_0, tick: 52}
  task_6: {agent: agent_2, tick: 120}
  task_7: {agent: agent_1, tick: 434}
  task_8: {agent: agent_5, tick: 213}
  task_9: {agent: agent_7, tick: 296}
  task_10: {agent: agent_3, tick: 306}
  task_11: {agent: agent_8, tick: 305}
  task_12: {agent: agent_6, tick: 212}
  task_13: {agent: agent_3, tick: 418}
  task_14: {agent: agent_8, tick: 183}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_7, tick: 132}
  task_17: {agent: agent_2, tick: 343}
  task_18: {agent: agent_7, tick: 438}
  task_19: {agent: agent_6, tick: 103}
  task_20: {agent: agent_9, tick: 440}
  task_21: {agent: agent_6, tick: 348}
  task_22: {agent: agent_3, tick: 366}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_3, tick: 98}
  task_25: {agent: agent_8, tick: 212}
  task_26: {agent: agent_1, tick: 312}
  task_27: {agent: agent_2, tick: 219}
  task_28: {agent: agent_5, tick: 322}
  task_29: {agent: agent_6, tick: 399}
  task_30: {agent: agent_2, tick: 69}
  task_31: {agent: agent_8, tick: 47}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 447}
  task_34: {agent: agent_2, tick: 409}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_3, tick: 462}
  task_37: {agent: agent_5, tick: 434}
  task_38: {agent: agent_5, tick: 60}
  task_39: {agent: agent_9, tick: 311}
  task_40: {agent: agent_2, tick: 445}
  task_41: {agent: agent_2, tick: 292}
  task_42: {agent: agent_0, tick: 98}
  task_43: {agent: agent_3, tick: 207}
  task_44: {agent: agent_7, tick: 223}
  task_45: {agent: agent_5, tick: 112}
  task_46: {agent: agent_7, tick: 357}
  task_47: {agent: agent_6, tick: 298}
  task_48: {agent: agent_4, tick: 118}
  task_49: {agent: agent_8, tick: 89}
wall_time_s: 0.31338574
