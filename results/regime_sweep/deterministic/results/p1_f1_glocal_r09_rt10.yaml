mission: problem_1
approach: glocal
seed: 111009
makespan_ticks: 356
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 110, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 355}
  task_1: {agent: agent_2, tick: 85}
  task_2: {agent: agent_9, tick: 156}
  task_3: {agent: agent_6, tick: 230}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_4, tick: 255}
  task_6: {agent: agent_3, tick: 172}
  task_7: {agent: agent_1, tick: 222}
  task_8: {agent: agent_2, tick: 137}
  task_9: {agent: agent_5, tick: 119}
  task_10: {agent: agent_3, tick: 273}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_1, tick: 275}
  task_14: {agent: agent_7, tick: 242}
  task_15: {agent: agent_7, tick: 163}
  task_16: {agent: agent_5, tick: 266}
  task_17: {agent: agent_9, tick: 262}
  task_18: {agent: agent_7, tick: 49}
  task_19: {agent: agent_8, tick: 274}
  task_20: {agent: agent_0, tick: 74}
  task_21: {agent: agent_5, tick: 62}
  task_22: {agent: agent_3, tick: 251}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_8, tick: 203}
  task_25: {agent: agent_7, tick: 271}
  task_26: {agent: agent_4, tick: 152}
  task_27: {agent: agent_2, tick: 269}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_6, tick: 48}
  task_30: {agent: agent_9, tick: 172}
  task_31: {agent: agent_5, tick: 181}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 95}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_3, tick: 137}
  task_36: {agent: agent_3, tick: 82}
  task_37: {agent: agent_1, tick: 155}
  task_38: {agent: agent_4, tick: 310}
  task_39: {agent: agent_6, tick: 349}
  task_40: {agent: agent_2, tick: 198}
  task_41: {agent: agent_5, tick: 225}
  task_42: {agent: agent_9, tick: 120}
  task_43: {agent: agent_8, tick: 147}
  task_44: {agent: agent_7, tick: 92}
  task_45: {agent: agent_6, tick: 305}
  task_46: {agent: agent_6, tick: 153}
  task_47: {agent: agent_6, tick: 133}
  task_48: {agent: agent_4, tick: 216}
  task_49: {agent: agent_8, tick: 58}
wall_time_s: 0.09117211
