mission: problem_1
approach: planner
seed: 112006
makespan_ticks: 469
tick_s: 1.0
failures:
  - {agent: agent_7, tick: 121, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_3, tick: 283, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 279}
  task_1: {agent: agent_0, tick: 336}
  task_2: {agent: agent_9, tick: 187}
  task_3: {agent: agent_4, tick: 121}
  task_4: {agent: agent_6, tick: 35}
  task_5: {agent: agent_0, tick: 107}
  task_6: {agent: agent_5, tick: 70}
  task_7: {agent: agent_6, tick: 117}
  task_8: {agent: agent_2, tick: 108}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_6, tick: 468}
  task_11: {agent: agent_5, tick: 186}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_6, tick: 410}
  task_14: {agent: agent_6, tick: 441}
  task_15: {agent: agent_8, tick: 242}
  task_16: {agent: agent_3, tick: 89}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_8, tick: 82}
  task_19: {agent: agent_8, tick: 464}
  task_20: {agent: agent_9, tick: 389}
  task_21: {agent: agent_5, tick: 408}
  task_22: {agent: agent_3, tick: 264}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_6, tick: 223}
  task_25: {agent: agent_3, tick: 193}
  task_26: {agent: agent_4, tick: 396}
  task_27: {agent: agent_2, tick: 415}
  task_28: {agent: agent_1, tick: 446}
  task_29: {agent: agent_1, tick: 111}
  task_30: {agent: agent_0, tick: 443}
  task_31: {agent: agent_3, tick: 46}
  task_32: {agent: agent_0, tick: 414}
  task_33: {agent: agent_5, tick: 454}
  task_34: {agent: agent_2, tick: 360}
  task_35: {agent: agent_6, tick: 185}
  task_36: {agent: agent_1, tick: 249}
  task_37: {agent: agent_1, tick: 381}
  task_38: {agent: agent_4, tick: 235}
  task_39: {agent: agent_9, tick: 270}
  task_40: {agent: agent_2, tick: 227}
  task_41: {agent: agent_2, tick: 459}
  task_42: {agent: agent_0, tick: 202}
  task_43: {agent: agent_8, tick: 374}
  task_44: {agent: agent_5, tick: 262}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_5, tick: 357}
  task_47: {agent: agent_0, tick: 64}
  task_48: {agent: agent_0, tick: 265}
  task_49: {agent: agent_5, tick: 219}
wall_time_s: 0.720863684
