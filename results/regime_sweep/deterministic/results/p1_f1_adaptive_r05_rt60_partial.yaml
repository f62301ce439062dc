mission: problem_1
approach: adaptive
seed: 111005
makespan_ticks: 340
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 110, repaired_by: agents, cause: injected, kind: partial, capability: lidar}
replans: {planner: 0, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 301}
  task_1: {agent: agent_1, tick: 194}
  task_2: {agent: agent_9, tick: 199}
  task_3: {agent: agent_4, tick: 217}
  task_4: {agent: agent_6, tick: 270}
  task_5: {agent: agent_4, tick: 262}
  task_6: {agent: agent_2, tick: 94}
  task_7: {agent: agent_2, tick: 71}
  task_8: {agent: agent_2, tick: 224}
  task_9: {agent: agent_8, tick: 76}
  task_10: {agent: agent_3, tick: 339}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_5, tick: 176}
  task_13: {agent: agent_3, tick: 255}
  task_14: {agent: agent_8, tick: 235}
  task_15: {agent: agent_8, tick: 157}
  task_16: {agent: agent_7, tick: 226}
  task_17: {agent: agent_9, tick: 139}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_5, tick: 282}
  task_20: {agent: agent_0, tick: 218}
  task_21: {agent: agent_6, tick: 187}
  task_22: {agent: agent_3, tick: 317}
  task_23: {agent: agent_4, tick: 95}
  task_24: {agent: agent_5, tick: 126}
  task_25: {agent: agent_8, tick: 264}
  task_26: {agent: agent_0, tick: 146}
  task_27: {agent: agent_3, tick: 131}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_6, tick: 226}
  task_30: {agent: agent_0, tick: 18}
  task_31: {agent: agent_7, tick: 284}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 102}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_5, tick: 210}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_3, tick: 203}
  task_38: {agent: agent_1, tick: 257}
  task_39: {agent: agent_9, tick: 282}
  task_40: {agent: agent_2, tick: 125}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_0, tick: 78}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_7, tick: 126}
  task_45: {agent: agent_5, tick: 58}
  task_46: {agent: agent_6, tick: 136}
  task_47: {agent: agent_0, tick: 281}
  task_48: {agent: agent_1, tick: 174}
  task_49: {agent: agent_7, tick: 169}
wall_time_s: 0.095829017
