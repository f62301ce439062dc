mission: problem_1
approach: planner
seed: 112005
makespan_ticks: 469
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 68, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_8, tick: 297, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 283}
  task_1: {agent: agent_2, tick: 125}
  task_2: {agent: agent_6, tick: 441}
  task_3: {agent: agent_6, tick: 239}
  task_4: {agent: agent_6, tick: 276}
  task_5: {agent: agent_1, tick: 366}
  task_6: {agent: agent_2, tick: 187}
  task_7: {agent: agent_1, tick: 199}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 219}
  task_10: {agent: agent_5, tick: 467}
  task_11: {agent: agent_5, tick: 248}
  task_12: {agent: agent_2, tick: 267}
  task_13: {agent: agent_5, tick: 396}
  task_14: {agent: agent_7, tick: 134}
  task_15: {agent: agent_6, tick: 421}
  task_16: {agent: agent_5, tick: 298}
  task_17: {agent: agent_9, tick: 418}
  task_18: {agent: agent_5, tick: 168}
  task_19: {agent: agent_7, tick: 465}
  task_20: {agent: agent_9, tick: 164}
  task_21: {agent: agent_2, tick: 468}
  task_22: {agent: agent_3, tick: 463}
  task_23: {agent: agent_3, tick: 270}
  task_24: {agent: agent_7, tick: 394}
  task_25: {agent: agent_5, tick: 435}
  task_26: {agent: agent_1, tick: 445}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_5, tick: 189}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_3, tick: 242}
  task_32: {agent: agent_2, tick: 398}
  task_33: {agent: agent_6, tick: 158}
  task_34: {agent: agent_3, tick: 194}
  task_35: {agent: agent_2, tick: 216}
  task_36: {agent: agent_4, tick: 178}
  task_37: {agent: agent_4, tick: 229}
  task_38: {agent: agent_4, tick: 464}
  task_39: {agent: agent_9, tick: 219}
  task_40: {agent: agent_9, tick: 297}
  task_41: {agent: agent_3, tick: 152}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_8, tick: 159}
  task_44: {agent: agent_5, tick: 53}
  task_45: {agent: agent_7, tick: 238}
  task_46: {agent: agent_6, tick: 38}
  task_47: {agent: agent_6, tick: 64}
  task_48: {agent: agent_4, tick: 400}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.25990186
