mission: problem_1
approach: planner
seed: 111012
makespan_ticks: 414
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 111, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 291}
  task_1: {agent: agent_4, tick: 320}
  task_2: {agent: agent_9, tick: 32}
  task_3: {agent: agent_4, tick: 404}
  task_4: {agent: agent_0, tick: 26}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_2, tick: 94}
  task_7: {agent: agent_1, tick: 395}
  task_8: {agent: agent_5, tick: 248}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_3, tick: 357}
  task_11: {agent: agent_6, tick: 257}
  task_12: {agent: agent_3, tick: 109}
  task_13: {agent: agent_3, tick: 273}
  task_14: {agent: agent_7, tick: 403}
  task_15: {agent: agent_8, tick: 326}
  task_16: {agent: agent_3, tick: 213}
  task_17: {agent: agent_9, tick: 402}
  task_18: {agent: agent_7, tick: 83}
  task_19: {agent: agent_7, tick: 283}
  task_20: {agent: agent_9, tick: 242}
  task_21: {agent: agent_6, tick: 411}
  task_22: {agent: agent_3, tick: 335}
  task_23: {agent: agent_0, tick: 82}
  task_24: {agent: agent_7, tick: 340}
  task_25: {agent: agent_3, tick: 390}
  task_26: {agent: agent_5, tick: 192}
  task_27: {agent: agent_6, tick: 176}
  task_28: {agent: agent_1, tick: 304}
  task_29: {agent: agent_0, tick: 201}
  task_30: {agent: agent_0, tick: 300}
  task_31: {agent: agent_8, tick: 413}
  task_32: {agent: agent_0, tick: 271}
  task_33: {agent: agent_6, tick: 353}
  task_34: {agent: agent_6, tick: 213}
  task_35: {agent: agent_5, tick: 292}
  task_36: {agent: agent_4, tick: 184}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 206}
  task_39: {agent: agent_9, tick: 160}
  task_40: {agent: agent_2, tick: 46}
  task_41: {agent: agent_6, tick: 110}
  task_42: {agent: agent_9, tick: 292}
  task_43: {agent: agent_5, tick: 363}
  task_44: {agent: agent_5, tick: 412}
  task_45: {agent: agent_7, tick: 204}
  task_46: {agent: agent_8, tick: 219}
  task_47: {agent: agent_0, tick: 365}
  task_48: {agent: agent_5, tick: 107}
  task_49: {agent: agent_8, tick: 368}
wall_time_s: 0.270169429
