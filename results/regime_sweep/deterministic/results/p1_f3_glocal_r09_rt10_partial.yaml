mission: problem_1
approach: glocal
seed: 113009
makespan_ticks: 390
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 215, repaired_by: agents, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_6, tick: 310, repaired_by: agents, cause: injected, kind: partial, capability: gripper}
replans: {planner: 0, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 77}
  task_1: {agent: agent_0, tick: 27}
  task_2: {agent: agent_2, tick: 28}
  task_3: {agent: agent_4, tick: 282}
  task_4: {agent: agent_1, tick: 156}
  task_5: {agent: agent_0, tick: 302}
  task_6: {agent: agent_3, tick: 252}
  task_7: {agent: agent_5, tick: 293}
  task_8: {agent: agent_2, tick: 110}
  task_9: {agent: agent_7, tick: 221}
  task_10: {agent: agent_3, tick: 301}
  task_11: {agent: agent_8, tick: 25}
  task_12: {agent: agent_2, tick: 158}
  task_13: {agent: agent_6, tick: 140}
  task_14: {agent: agent_8, tick: 158}
  task_15: {agent: agent_7, tick: 155}
  task_16: {agent: agent_8, tick: 74}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_3, tick: 104}
  task_19: {agent: agent_8, tick: 308}
  task_20: {agent: agent_0, tick: 144}
  task_21: {agent: agent_3, tick: 166}
  task_22: {agent: agent_2, tick: 293}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_8, tick: 237}
  task_25: {agent: agent_8, tick: 122}
  task_26: {agent: agent_1, tick: 126}
  task_27: {agent: agent_6, tick: 310}
  task_28: {agent: agent_4, tick: 102}
  task_29: {agent: agent_1, tick: 210}
  task_30: {agent: agent_2, tick: 44}
  task_31: {agent: agent_7, tick: 304}
  task_32: {agent: agent_9, tick: 179}
  task_33: {agent: agent_5, tick: 87}
  task_34: {agent: agent_6, tick: 205}
  task_35: {agent: agent_5, tick: 230}
  task_36: {agent: agent_1, tick: 310}
  task_37: {agent: agent_6, tick: 88}
  task_38: {agent: agent_0, tick: 207}
  task_39: {agent: agent_9, tick: 311}
  task_40: {agent: agent_9, tick: 389}
  task_41: {agent: agent_6, tick: 262}
  task_42: {agent: agent_9, tick: 243}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_7, tick: 188}
  task_45: {agent: agent_5, tick: 180}
  task_46: {agent: agent_5, tick: 39}
  task_47: {agent: agent_0, tick: 259}
  task_48: {agent: agent_4, tick: 204}
  task_49: {agent: agent_7, tick: 260}
wall_time_s: 0.104085623
