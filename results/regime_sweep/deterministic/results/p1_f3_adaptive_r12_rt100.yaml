mission: problem_1
approach: adaptive
seed: 113012
makespan_ticks: 594
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 131, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_2, tick: 238, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_5, tick: 475, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 3}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 122}
  task_1: {agent: agent_1, tick: 251}
  task_2: {agent: agent_0, tick: 211}
  task_3: {agent: agent_1, tick: 336}
  task_4: {agent: agent_1, tick: 150}
  task_5: {agent: agent_5, tick: 286}
  task_6: {agent: agent_5, tick: 207}
  task_7: {agent: agent_5, tick: 184}
  task_8: {agent: agent_3, tick: 257}
  task_9: {agent: agent_6, tick: 263}
  task_10: {agent: agent_5, tick: 96}
  task_11: {agent: agent_6, tick: 212}
  task_12: {agent: agent_3, tick: 306}
  task_13: {agent: agent_4, tick: 71}
  task_14: {agent: agent_3, tick: 92}
  task_15: {agent: agent_7, tick: 97}
  task_16: {agent: agent_7, tick: 158}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_6, tick: 310}
  task_19: {agent: agent_8, tick: 150}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_5, tick: 350}
  task_22: {agent: agent_3, tick: 593}
  task_23: {agent: agent_6, tick: 80}
  task_24: {agent: agent_3, tick: 189}
  task_25: {agent: agent_7, tick: 296}
  task_26: {agent: agent_1, tick: 230}
  task_27: {agent: agent_6, tick: 183}
  task_28: {agent: agent_1, tick: 127}
  task_29: {agent: agent_0, tick: 165}
  task_30: {agent: agent_0, tick: 226}
  task_31: {agent: agent_7, tick: 215}
  task_32: {agent: agent_9, tick: 179}
  task_33: {agent: agent_5, tick: 396}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_3, tick: 150}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_0, tick: 294}
  task_38: {agent: agent_2, tick: 196}
  task_39: {agent: agent_9, tick: 311}
  task_40: {agent: agent_0, tick: 311}
  task_41: {agent: agent_6, tick: 135}
  task_42: {agent: agent_9, tick: 243}
  task_43: {agent: agent_8, tick: 240}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_3, tick: 353}
  task_46: {agent: agent_8, tick: 311}
  task_47: {agent: agent_0, tick: 122}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.091061176
