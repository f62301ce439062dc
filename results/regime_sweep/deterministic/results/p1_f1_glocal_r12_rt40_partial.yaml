mission: problem_1
approach: glocal
seed: 111012
makespan_ticks: 346
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 111, repaired_by: agents, cause: injected, kind: partial, capability: gripper}
replans: {planner: 0, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 265}
  task_1: {agent: agent_2, tick: 215}
  task_2: {agent: agent_9, tick: 32}
  task_3: {agent: agent_1, tick: 135}
  task_4: {agent: agent_0, tick: 26}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_2, tick: 94}
  task_7: {agent: agent_4, tick: 131}
  task_8: {agent: agent_2, tick: 193}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_6, tick: 319}
  task_11: {agent: agent_7, tick: 235}
  task_12: {agent: agent_3, tick: 109}
  task_13: {agent: agent_4, tick: 184}
  task_14: {agent: agent_8, tick: 290}
  task_15: {agent: agent_5, tick: 228}
  task_16: {agent: agent_7, tick: 310}
  task_17: {agent: agent_0, tick: 120}
  task_18: {agent: agent_7, tick: 83}
  task_19: {agent: agent_8, tick: 126}
  task_20: {agent: agent_0, tick: 313}
  task_21: {agent: agent_3, tick: 271}
  task_22: {agent: agent_6, tick: 298}
  task_23: {agent: agent_0, tick: 82}
  task_24: {agent: agent_8, tick: 183}
  task_25: {agent: agent_8, tick: 254}
  task_26: {agent: agent_1, tick: 212}
  task_27: {agent: agent_6, tick: 158}
  task_28: {agent: agent_5, tick: 315}
  task_29: {agent: agent_1, tick: 268}
  task_30: {agent: agent_9, tick: 345}
  task_31: {agent: agent_7, tick: 267}
  task_32: {agent: agent_9, tick: 316}
  task_33: {agent: agent_3, tick: 317}
  task_34: {agent: agent_6, tick: 195}
  task_35: {agent: agent_2, tick: 123}
  task_36: {agent: agent_0, tick: 195}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_4, tick: 307}
  task_39: {agent: agent_9, tick: 114}
  task_40: {agent: agent_2, tick: 46}
  task_41: {agent: agent_6, tick: 110}
  task_42: {agent: agent_9, tick: 187}
  task_43: {agent: agent_7, tick: 182}
  task_44: {agent: agent_5, tick: 157}
  task_45: {agent: agent_3, tick: 157}
  task_46: {agent: agent_3, tick: 220}
  task_47: {agent: agent_9, tick: 235}
  task_48: {agent: agent_5, tick: 107}
  task_49: {agent: agent_5, tick: 271}
wall_time_s: 0.10374579
