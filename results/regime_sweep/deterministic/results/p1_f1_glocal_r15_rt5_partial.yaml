mission: problem_1
approach: glocal
seed: 111015
makespan_ticks: 315
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 85, repaired_by: agents, cause: injected, kind: partial, capability: gripper}
replans: {planner: 0, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 285}
  task_1: {agent: agent_4, tick: 177}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_1, tick: 258}
  task_4: {agent: agent_1, tick: 167}
  task_5: {agent: agent_4, tick: 145}
  task_6: {agent: agent_6, tick: 283}
  task_7: {agent: agent_2, tick: 147}
  task_8: {agent: agent_5, tick: 120}
  task_9: {agent: agent_8, tick: 161}
  task_10: {agent: agent_2, tick: 196}
  task_11: {agent: agent_3, tick: 81}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_7, tick: 291}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_5, tick: 256}
  task_17: {agent: agent_0, tick: 291}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_7, tick: 218}
  task_20: {agent: agent_0, tick: 74}
  task_21: {agent: agent_6, tick: 187}
  task_22: {agent: agent_2, tick: 256}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_7, tick: 147}
  task_25: {agent: agent_8, tick: 291}
  task_26: {agent: agent_0, tick: 145}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_3, tick: 131}
  task_29: {agent: agent_0, tick: 202}
  task_30: {agent: agent_6, tick: 233}
  task_31: {agent: agent_3, tick: 176}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 102}
  task_34: {agent: agent_5, tick: 293}
  task_35: {agent: agent_2, tick: 84}
  task_36: {agent: agent_3, tick: 285}
  task_37: {agent: agent_1, tick: 136}
  task_38: {agent: agent_4, tick: 240}
  task_39: {agent: agent_9, tick: 162}
  task_40: {agent: agent_6, tick: 314}
  task_41: {agent: agent_3, tick: 220}
  task_42: {agent: agent_9, tick: 235}
  task_43: {agent: agent_5, tick: 198}
  task_44: {agent: agent_8, tick: 195}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_6, tick: 136}
  task_47: {agent: agent_9, tick: 283}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_8, tick: 122}
wall_time_s: 0.171837482
