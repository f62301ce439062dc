mission: problem_1
approach: glocal
seed: 111019
makespan_ticks: 365
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 152, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 280}
  task_1: {agent: agent_1, tick: 147}
  task_2: {agent: agent_9, tick: 223}
  task_3: {agent: agent_4, tick: 289}
  task_4: {agent: agent_4, tick: 124}
  task_5: {agent: agent_0, tick: 167}
  task_6: {agent: agent_2, tick: 43}
  task_7: {agent: agent_1, tick: 237}
  task_8: {agent: agent_6, tick: 64}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_2, tick: 143}
  task_11: {agent: agent_7, tick: 47}
  task_12: {agent: agent_6, tick: 282}
  task_13: {agent: agent_5, tick: 99}
  task_14: {agent: agent_5, tick: 130}
  task_15: {agent: agent_7, tick: 364}
  task_16: {agent: agent_7, tick: 122}
  task_17: {agent: agent_0, tick: 287}
  task_18: {agent: agent_8, tick: 150}
  task_19: {agent: agent_6, tick: 229}
  task_20: {agent: agent_0, tick: 74}
  task_21: {agent: agent_3, tick: 335}
  task_22: {agent: agent_2, tick: 122}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_7, tick: 216}
  task_25: {agent: agent_5, tick: 160}
  task_26: {agent: agent_1, tick: 126}
  task_27: {agent: agent_5, tick: 291}
  task_28: {agent: agent_4, tick: 102}
  task_29: {agent: agent_3, tick: 229}
  task_30: {agent: agent_9, tick: 207}
  task_31: {agent: agent_7, tick: 79}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_3, tick: 276}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 205}
  task_36: {agent: agent_5, tick: 221}
  task_37: {agent: agent_1, tick: 291}
  task_38: {agent: agent_0, tick: 138}
  task_39: {agent: agent_6, tick: 154}
  task_40: {agent: agent_9, tick: 271}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_9, tick: 172}
  task_43: {agent: agent_7, tick: 286}
  task_44: {agent: agent_3, tick: 188}
  task_45: {agent: agent_6, tick: 111}
  task_46: {agent: agent_8, tick: 96}
  task_47: {agent: agent_9, tick: 112}
  task_48: {agent: agent_4, tick: 211}
  task_49: {agent: agent_3, tick: 133}
wall_time_s: 0.090451473
