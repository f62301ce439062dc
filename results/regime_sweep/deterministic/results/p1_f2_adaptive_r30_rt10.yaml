mission: problem_1
approach: adaptive
seed: 112030
makespan_ticks: 427
tick_s: 1.0
failures:
  - {agent: agent_1, tick: 180, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_5, tick: 296, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 1, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 259}
  task_1: {agent: agent_4, tick: 260}
  task_2: {agent: agent_6, tick: 216}
  task_3: {agent: agent_0, tick: 356}
  task_4: {agent: agent_0, tick: 94}
  task_5: {agent: agent_4, tick: 227}
  task_6: {agent: agent_2, tick: 140}
  task_7: {agent: agent_4, tick: 350}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 226}
  task_10: {agent: agent_3, tick: 123}
  task_11: {agent: agent_8, tick: 136}
  task_12: {agent: agent_3, tick: 426}
  task_13: {agent: agent_2, tick: 341}
  task_14: {agent: agent_3, tick: 96}
  task_15: {agent: agent_7, tick: 175}
  task_16: {agent: agent_8, tick: 60}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_7, tick: 363}
  task_19: {agent: agent_8, tick: 352}
  task_20: {agent: agent_9, tick: 276}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_3, tick: 239}
  task_23: {agent: agent_6, tick: 80}
  task_24: {agent: agent_7, tick: 79}
  task_25: {agent: agent_3, tick: 60}
  task_26: {agent: agent_1, tick: 166}
  task_27: {agent: agent_6, tick: 306}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_5, tick: 141}
  task_30: {agent: agent_2, tick: 90}
  task_31: {agent: agent_8, tick: 117}
  task_32: {agent: agent_0, tick: 72}
  task_33: {agent: agent_5, tick: 108}
  task_34: {agent: agent_2, tick: 267}
  task_35: {agent: agent_3, tick: 294}
  task_36: {agent: agent_2, tick: 216}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_4, tick: 173}
  task_39: {agent: agent_9, tick: 331}
  task_40: {agent: agent_9, tick: 138}
  task_41: {agent: agent_6, tick: 135}
  task_42: {agent: agent_0, tick: 231}
  task_43: {agent: agent_3, tick: 365}
  task_44: {agent: agent_7, tick: 313}
  task_45: {agent: agent_8, tick: 412}
  task_46: {agent: agent_7, tick: 252}
  task_47: {agent: agent_0, tick: 279}
  task_48: {agent: agent_0, tick: 180}
  task_49: {agent: agent_6, tick: 357}
wall_time_s: 0.175941919
