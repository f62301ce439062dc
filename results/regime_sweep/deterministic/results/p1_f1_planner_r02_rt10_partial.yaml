mission: problem_1
approach: planner
seed: 111002
makespan_ticks: 327
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 85, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 62}
  task_1: {agent: agent_1, tick: 138}
  task_2: {agent: agent_9, tick: 320}
  task_3: {agent: agent_1, tick: 222}
  task_4: {agent: agent_1, tick: 259}
  task_5: {agent: agent_4, tick: 318}
  task_6: {agent: agent_6, tick: 234}
  task_7: {agent: agent_6, tick: 285}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 62}
  task_10: {agent: agent_3, tick: 221}
  task_11: {agent: agent_8, tick: 317}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_3, tick: 187}
  task_14: {agent: agent_3, tick: 72}
  task_15: {agent: agent_7, tick: 261}
  task_16: {agent: agent_3, tick: 21}
  task_17: {agent: agent_0, tick: 310}
  task_18: {agent: agent_5, tick: 239}
  task_19: {agent: agent_3, tick: 320}
  task_20: {agent: agent_9, tick: 202}
  task_21: {agent: agent_5, tick: 149}
  task_22: {agent: agent_3, tick: 144}
  task_23: {agent: agent_5, tick: 326}
  task_24: {agent: agent_6, tick: 199}
  task_25: {agent: agent_8, tick: 235}
  task_26: {agent: agent_4, tick: 161}
  task_27: {agent: agent_2, tick: 272}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_5, tick: 260}
  task_30: {agent: agent_0, tick: 220}
  task_31: {agent: agent_8, tick: 155}
  task_32: {agent: agent_6, tick: 69}
  task_33: {agent: agent_5, tick: 195}
  task_34: {agent: agent_2, tick: 217}
  task_35: {agent: agent_6, tick: 315}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_1, tick: 322}
  task_38: {agent: agent_4, tick: 289}
  task_39: {agent: agent_0, tick: 163}
  task_40: {agent: agent_9, tick: 268}
  task_41: {agent: agent_2, tick: 317}
  task_42: {agent: agent_9, tick: 129}
  task_43: {agent: agent_7, tick: 183}
  task_44: {agent: agent_6, tick: 116}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_7, tick: 325}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_4, tick: 224}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.183385618
