mission: problem_1
approach: adaptive
seed: 113012
makespan_ticks: 382
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 131, repaired_by: agents, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 222, repaired_by: agents, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_5, tick: 334, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 3}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 122}
  task_1: {agent: agent_4, tick: 197}
  task_2: {agent: agent_0, tick: 211}
  task_3: {agent: agent_1, tick: 311}
  task_4: {agent: agent_1, tick: 150}
  task_5: {agent: agent_4, tick: 238}
  task_6: {agent: agent_5, tick: 156}
  task_7: {agent: agent_4, tick: 144}
  task_8: {agent: agent_3, tick: 220}
  task_9: {agent: agent_6, tick: 263}
  task_10: {agent: agent_5, tick: 96}
  task_11: {agent: agent_6, tick: 212}
  task_12: {agent: agent_2, tick: 181}
  task_13: {agent: agent_4, tick: 71}
  task_14: {agent: agent_3, tick: 92}
  task_15: {agent: agent_7, tick: 97}
  task_16: {agent: agent_7, tick: 158}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_6, tick: 310}
  task_19: {agent: agent_8, tick: 150}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_5, tick: 307}
  task_22: {agent: agent_2, tick: 283}
  task_23: {agent: agent_6, tick: 80}
  task_24: {agent: agent_5, tick: 206}
  task_25: {agent: agent_7, tick: 296}
  task_26: {agent: agent_1, tick: 230}
  task_27: {agent: agent_6, tick: 183}
  task_28: {agent: agent_1, tick: 127}
  task_29: {agent: agent_0, tick: 165}
  task_30: {agent: agent_0, tick: 226}
  task_31: {agent: agent_7, tick: 215}
  task_32: {agent: agent_9, tick: 179}
  task_33: {agent: agent_6, tick: 381}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_3, tick: 150}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_2, tick: 353}
  task_38: {agent: agent_4, tick: 293}
  task_39: {agent: agent_9, tick: 311}
  task_40: {agent: agent_0, tick: 273}
  task_41: {agent: agent_6, tick: 135}
  task_42: {agent: agent_9, tick: 243}
  task_43: {agent: agent_8, tick: 300}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 210}
  task_46: {agent: agent_8, tick: 371}
  task_47: {agent: agent_0, tick: 122}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.096203381
