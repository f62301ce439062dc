mission: problem_1
approach: adaptive
seed: 113005
makespan_ticks: 510
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 232, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_9, tick: 340, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_6, tick: 377, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 3}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 211}
  task_1: {agent: agent_5, tick: 207}
  task_2: {agent: agent_9, tick: 237}
  task_3: {agent: agent_5, tick: 168}
  task_4: {agent: agent_0, tick: 36}
  task_5: {agent: agent_1, tick: 297}
  task_6: {agent: agent_3, tick: 142}
  task_7: {agent: agent_4, tick: 93}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_7, tick: 137}
  task_10: {agent: agent_6, tick: 138}
  task_11: {agent: agent_6, tick: 298}
  task_12: {agent: agent_6, tick: 69}
  task_13: {agent: agent_1, tick: 105}
  task_14: {agent: agent_8, tick: 141}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_8, tick: 90}
  task_17: {agent: agent_0, tick: 166}
  task_18: {agent: agent_8, tick: 292}
  task_19: {agent: agent_5, tick: 297}
  task_20: {agent: agent_9, tick: 151}
  task_21: {agent: agent_2, tick: 172}
  task_22: {agent: agent_3, tick: 297}
  task_23: {agent: agent_0, tick: 128}
  task_24: {agent: agent_3, tick: 210}
  task_25: {agent: agent_6, tick: 172}
  task_26: {agent: agent_4, tick: 184}
  task_27: {agent: agent_6, tick: 270}
  task_28: {agent: agent_0, tick: 89}
  task_29: {agent: agent_4, tick: 303}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_8, tick: 47}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 87}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_3, tick: 171}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_3, tick: 103}
  task_38: {agent: agent_1, tick: 267}
  task_39: {agent: agent_2, tick: 509}
  task_40: {agent: agent_9, tick: 286}
  task_41: {agent: agent_2, tick: 289}
  task_42: {agent: agent_9, tick: 201}
  task_43: {agent: agent_7, tick: 228}
  task_44: {agent: agent_7, tick: 104}
  task_45: {agent: agent_7, tick: 298}
  task_46: {agent: agent_5, tick: 39}
  task_47: {agent: agent_2, tick: 123}
  task_48: {agent: agent_4, tick: 248}
  task_49: {agent: agent_8, tick: 227}
wall_time_s: 0.097867265
