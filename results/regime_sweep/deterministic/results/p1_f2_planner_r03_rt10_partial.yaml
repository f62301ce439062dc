mission: problem_1
approach: planner
seed: 112003
makespan_ticks: 440
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 87, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_3, tick: 280, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 342}
  task_1: {agent: agent_5, tick: 24}
  task_2: {agent: agent_2, tick: 38}
  task_3: {agent: agent_4, tick: 435}
  task_4: {agent: agent_4, tick: 183}
  task_5: {agent: agent_3, tick: 348}
  task_6: {agent: agent_3, tick: 223}
  task_7: {agent: agent_0, tick: 195}
  task_8: {agent: agent_5, tick: 75}
  task_9: {agent: agent_8, tick: 156}
  task_10: {agent: agent_3, tick: 112}
  task_11: {agent: agent_8, tick: 196}
  task_12: {agent: agent_5, tick: 424}
  task_13: {agent: agent_3, tick: 70}
  task_14: {agent: agent_6, tick: 397}
  task_15: {agent: agent_8, tick: 349}
  task_16: {agent: agent_8, tick: 410}
  task_17: {agent: agent_9, tick: 388}
  task_18: {agent: agent_3, tick: 414}
  task_19: {agent: agent_7, tick: 340}
  task_20: {agent: agent_9, tick: 178}
  task_21: {agent: agent_5, tick: 184}
  task_22: {agent: agent_3, tick: 171}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_7, tick: 398}
  task_25: {agent: agent_6, tick: 360}
  task_26: {agent: agent_4, tick: 152}
  task_27: {agent: agent_2, tick: 259}
  task_28: {agent: agent_1, tick: 158}
  task_29: {agent: agent_4, tick: 236}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_6, tick: 119}
  task_32: {agent: agent_9, tick: 264}
  task_33: {agent: agent_2, tick: 439}
  task_34: {agent: agent_6, tick: 167}
  task_35: {agent: agent_5, tick: 261}
  task_36: {agent: agent_6, tick: 222}
  task_37: {agent: agent_0, tick: 249}
  task_38: {agent: agent_1, tick: 267}
  task_39: {agent: agent_0, tick: 349}
  task_40: {agent: agent_6, tick: 230}
  task_41: {agent: agent_2, tick: 325}
  task_42: {agent: agent_2, tick: 143}
  task_43: {agent: agent_7, tick: 197}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 373}
  task_46: {agent: agent_7, tick: 83}
  task_47: {agent: agent_0, tick: 434}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.293584168
