mission: problem_1
approach: planner
seed: 111007
makespan_ticks: 391
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 81, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 175}
  task_1: {agent: agent_4, tick: 344}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_1, tick: 181}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_0, tick: 146}
  task_6: {agent: agent_5, tick: 205}
  task_7: {agent: agent_1, tick: 286}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_6, tick: 276}
  task_10: {agent: agent_2, tick: 390}
  task_11: {agent: agent_7, tick: 310}
  task_12: {agent: agent_5, tick: 267}
  task_13: {agent: agent_1, tick: 387}
  task_14: {agent: agent_8, tick: 390}
  task_15: {agent: agent_3, tick: 255}
  task_16: {agent: agent_7, tick: 385}
  task_17: {agent: agent_2, tick: 243}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_8, tick: 188}
  task_20: {agent: agent_0, tick: 298}
  task_21: {agent: agent_6, tick: 196}
  task_22: {agent: agent_2, tick: 369}
  task_23: {agent: agent_2, tick: 204}
  task_24: {agent: agent_7, tick: 157}
  task_25: {agent: agent_8, tick: 353}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_3, tick: 307}
  task_29: {agent: agent_6, tick: 236}
  task_30: {agent: agent_0, tick: 383}
  task_31: {agent: agent_7, tick: 342}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 386}
  task_34: {agent: agent_3, tick: 142}
  task_35: {agent: agent_5, tick: 170}
  task_36: {agent: agent_1, tick: 339}
  task_37: {agent: agent_6, tick: 386}
  task_38: {agent: agent_4, tick: 314}
  task_39: {agent: agent_0, tick: 217}
  task_40: {agent: agent_6, tick: 337}
  task_41: {agent: agent_3, tick: 373}
  task_42: {agent: agent_0, tick: 348}
  task_43: {agent: agent_8, tick: 278}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 220}
  task_46: {agent: agent_5, tick: 337}
  task_47: {agent: agent_6, tick: 147}
  task_48: {agent: agent_4, tick: 250}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.173689714
