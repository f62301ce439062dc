mission: problem_1
approach: planner
seed: 111009
makespan_ticks: 362
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 110, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 260}
  task_1: {agent: agent_2, tick: 85}
  task_2: {agent: agent_9, tick: 186}
  task_3: {agent: agent_1, tick: 358}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_4, tick: 160}
  task_6: {agent: agent_2, tick: 171}
  task_7: {agent: agent_3, tick: 169}
  task_8: {agent: agent_5, tick: 208}
  task_9: {agent: agent_7, tick: 235}
  task_10: {agent: agent_6, tick: 348}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_4, tick: 361}
  task_14: {agent: agent_6, tick: 268}
  task_15: {agent: agent_8, tick: 192}
  task_16: {agent: agent_7, tick: 308}
  task_17: {agent: agent_2, tick: 355}
  task_18: {agent: agent_7, tick: 49}
  task_19: {agent: agent_3, tick: 360}
  task_20: {agent: agent_0, tick: 74}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_6, tick: 326}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_3, tick: 219}
  task_25: {agent: agent_7, tick: 356}
  task_26: {agent: agent_1, tick: 277}
  task_27: {agent: agent_5, tick: 353}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_6, tick: 48}
  task_30: {agent: agent_6, tick: 190}
  task_31: {agent: agent_7, tick: 175}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 95}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 251}
  task_36: {agent: agent_3, tick: 82}
  task_37: {agent: agent_2, tick: 226}
  task_38: {agent: agent_4, tick: 215}
  task_39: {agent: agent_9, tick: 336}
  task_40: {agent: agent_9, tick: 234}
  task_41: {agent: agent_2, tick: 304}
  task_42: {agent: agent_9, tick: 149}
  task_43: {agent: agent_8, tick: 262}
  task_44: {agent: agent_7, tick: 92}
  task_45: {agent: agent_3, tick: 281}
  task_46: {agent: agent_8, tick: 332}
  task_47: {agent: agent_6, tick: 137}
  task_48: {agent: agent_1, tick: 215}
  task_49: {agent: agent_8, tick: 58}
wall_time_s: 0.175394799
