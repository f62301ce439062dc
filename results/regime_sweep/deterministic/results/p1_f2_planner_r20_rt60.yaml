mission: problem_1
approach: planner
seed: 112020
makespan_ticks: 552
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 85, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_3, tick: 287, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 551}
  task_1: {agent: agent_1, tick: 188}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_1, tick: 482}
  task_4: {agent: agent_2, tick: 239}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_4, tick: 405}
  task_8: {agent: agent_6, tick: 223}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_5, tick: 244}
  task_11: {agent: agent_7, tick: 250}
  task_12: {agent: agent_6, tick: 271}
  task_13: {agent: agent_4, tick: 458}
  task_14: {agent: agent_5, tick: 426}
  task_15: {agent: agent_8, tick: 443}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_0, tick: 550}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_7, tick: 539}
  task_20: {agent: agent_0, tick: 419}
  task_21: {agent: agent_2, tick: 192}
  task_22: {agent: agent_5, tick: 396}
  task_23: {agent: agent_0, tick: 512}
  task_24: {agent: agent_7, tick: 467}
  task_25: {agent: agent_8, tick: 528}
  task_26: {agent: agent_4, tick: 200}
  task_27: {agent: agent_6, tick: 503}
  task_28: {agent: agent_5, tick: 519}
  task_29: {agent: agent_0, tick: 180}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_6, tick: 453}
  task_32: {agent: agent_0, tick: 84}
  task_33: {agent: agent_3, tick: 236}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 280}
  task_38: {agent: agent_1, tick: 251}
  task_39: {agent: agent_2, tick: 516}
  task_40: {agent: agent_2, tick: 281}
  task_41: {agent: agent_6, tick: 547}
  task_42: {agent: agent_2, tick: 448}
  task_43: {agent: agent_7, tick: 196}
  task_44: {agent: agent_7, tick: 385}
  task_45: {agent: agent_8, tick: 241}
  task_46: {agent: agent_8, tick: 163}
  task_47: {agent: agent_0, tick: 230}
  task_48: {agent: agent_1, tick: 403}
  task_49: {agent: agent_7, tick: 283}
wall_time_s: 0.442176096
