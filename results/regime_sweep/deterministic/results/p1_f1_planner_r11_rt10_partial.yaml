mission: problem_1
approach: planner
seed: 111011
makespan_ticks: 352
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 212, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 129}
  task_1: {agent: agent_0, tick: 255}
  task_2: {agent: agent_0, tick: 200}
  task_3: {agent: agent_1, tick: 192}
  task_4: {agent: agent_0, tick: 181}
  task_5: {agent: agent_6, tick: 37}
  task_6: {agent: agent_3, tick: 190}
  task_7: {agent: agent_2, tick: 128}
  task_8: {agent: agent_3, tick: 283}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_6, tick: 314}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_1, tick: 314}
  task_14: {agent: agent_8, tick: 345}
  task_15: {agent: agent_7, tick: 281}
  task_16: {agent: agent_3, tick: 50}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_7, tick: 83}
  task_19: {agent: agent_8, tick: 272}
  task_20: {agent: agent_0, tick: 321}
  task_21: {agent: agent_2, tick: 301}
  task_22: {agent: agent_3, tick: 138}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_8, tick: 157}
  task_25: {agent: agent_6, tick: 347}
  task_26: {agent: agent_5, tick: 344}
  task_27: {agent: agent_5, tick: 163}
  task_28: {agent: agent_4, tick: 128}
  task_29: {agent: agent_1, tick: 111}
  task_30: {agent: agent_9, tick: 291}
  task_31: {agent: agent_8, tick: 57}
  task_32: {agent: agent_9, tick: 179}
  task_33: {agent: agent_6, tick: 122}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 158}
  task_36: {agent: agent_6, tick: 264}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_4, tick: 349}
  task_39: {agent: agent_0, tick: 69}
  task_40: {agent: agent_9, tick: 338}
  task_41: {agent: agent_5, tick: 115}
  task_42: {agent: agent_9, tick: 256}
  task_43: {agent: agent_7, tick: 351}
  task_44: {agent: agent_6, tick: 180}
  task_45: {agent: agent_3, tick: 330}
  task_46: {agent: agent_6, tick: 73}
  task_47: {agent: agent_2, tick: 331}
  task_48: {agent: agent_4, tick: 285}
  task_49: {agent: agent_7, tick: 141}
wall_time_s: 0.165668837
