mission: problem_1
approach: planner
seed: 111002
makespan_ticks: 339
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 85, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 62}
  task_1: {agent: agent_5, tick: 119}
  task_2: {agent: agent_9, tick: 235}
  task_3: {agent: agent_1, tick: 338}
  task_4: {agent: agent_4, tick: 193}
  task_5: {agent: agent_6, tick: 259}
  task_6: {agent: agent_2, tick: 190}
  task_7: {agent: agent_1, tick: 152}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 62}
  task_10: {agent: agent_3, tick: 153}
  task_11: {agent: agent_8, tick: 253}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_1, tick: 205}
  task_14: {agent: agent_3, tick: 72}
  task_15: {agent: agent_7, tick: 312}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_9, tick: 321}
  task_18: {agent: agent_8, tick: 330}
  task_19: {agent: agent_7, tick: 158}
  task_20: {agent: agent_9, tick: 184}
  task_21: {agent: agent_6, tick: 194}
  task_22: {agent: agent_3, tick: 131}
  task_23: {agent: agent_3, tick: 322}
  task_24: {agent: agent_7, tick: 216}
  task_25: {agent: agent_8, tick: 172}
  task_26: {agent: agent_4, tick: 274}
  task_27: {agent: agent_2, tick: 328}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_6, tick: 127}
  task_30: {agent: agent_9, tick: 219}
  task_31: {agent: agent_3, tick: 294}
  task_32: {agent: agent_6, tick: 69}
  task_33: {agent: agent_5, tick: 314}
  task_34: {agent: agent_2, tick: 272}
  task_35: {agent: agent_2, tick: 155}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_4, tick: 162}
  task_38: {agent: agent_6, tick: 315}
  task_39: {agent: agent_2, tick: 101}
  task_40: {agent: agent_2, tick: 220}
  task_41: {agent: agent_3, tick: 263}
  task_42: {agent: agent_9, tick: 111}
  task_43: {agent: agent_5, tick: 198}
  task_44: {agent: agent_5, tick: 247}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_6, tick: 218}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 337}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.172875208
