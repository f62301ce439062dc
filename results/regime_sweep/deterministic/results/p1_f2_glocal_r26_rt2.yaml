mission: problem_1
approach: glocal
seed: 112026
makespan_ticks: 510
tick_s: 1.0
failures:
  - {agent: agent_1, tick: 85, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_2, tick: 365, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 85}
  task_1: {agent: agent_0, tick: 169}
  task_2: {agent: agent_2, tick: 60}
  task_3: {agent: agent_4, tick: 294}
  task_4: {agent: agent_2, tick: 41}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_2, tick: 115}
  task_7: {agent: agent_2, tick: 166}
  task_8: {agent: agent_5, tick: 144}
  task_9: {agent: agent_8, tick: 248}
  task_10: {agent: agent_2, tick: 215}
  task_11: {agent: agent_5, tick: 243}
  task_12: {agent: agent_3, tick: 184}
  task_13: {agent: agent_2, tick: 318}
  task_14: {agent: agent_7, tick: 155}
  task_15: {agent: agent_3, tick: 108}
  task_16: {agent: agent_7, tick: 71}
  task_17: {agent: agent_6, tick: 238}
  task_18: {agent: agent_8, tick: 295}
  task_19: {agent: agent_3, tick: 290}
  task_20: {agent: agent_0, tick: 234}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_2, tick: 275}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 234}
  task_25: {agent: agent_7, tick: 119}
  task_26: {agent: agent_4, tick: 152}
  task_27: {agent: agent_6, tick: 300}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_0, tick: 110}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_8, tick: 47}
  task_32: {agent: agent_0, tick: 72}
  task_33: {agent: agent_6, tick: 133}
  task_34: {agent: agent_6, tick: 403}
  task_35: {agent: agent_3, tick: 218}
  task_36: {agent: agent_6, tick: 458}
  task_37: {agent: agent_6, tick: 509}
  task_38: {agent: agent_0, tick: 297}
  task_39: {agent: agent_9, tick: 167}
  task_40: {agent: agent_9, tick: 65}
  task_41: {agent: agent_5, tick: 296}
  task_42: {agent: agent_9, tick: 241}
  task_43: {agent: agent_8, tick: 189}
  task_44: {agent: agent_8, tick: 110}
  task_45: {agent: agent_7, tick: 296}
  task_46: {agent: agent_6, tick: 84}
  task_47: {agent: agent_9, tick: 289}
  task_48: {agent: agent_4, tick: 216}
  task_49: {agent: agent_5, tick: 220}
wall_time_s: 0.096462444
