mission: problem_1
approach: adaptive
seed: 111006
makespan_ticks: 412
tick_s: 1.0
failures:
  - {agent: agent_1, tick: 101, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 158}
  task_1: {agent: agent_2, tick: 215}
  task_2: {agent: agent_9, tick: 140}
  task_3: {agent: agent_0, tick: 317}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_0, tick: 196}
  task_6: {agent: agent_2, tick: 43}
  task_7: {agent: agent_2, tick: 94}
  task_8: {agent: agent_2, tick: 193}
  task_9: {agent: agent_7, tick: 277}
  task_10: {agent: agent_5, tick: 147}
  task_11: {agent: agent_8, tick: 46}
  task_12: {agent: agent_6, tick: 241}
  task_13: {agent: agent_4, tick: 292}
  task_14: {agent: agent_5, tick: 184}
  task_15: {agent: agent_7, tick: 155}
  task_16: {agent: agent_5, tick: 255}
  task_17: {agent: agent_9, tick: 271}
  task_18: {agent: agent_7, tick: 237}
  task_19: {agent: agent_8, tick: 285}
  task_20: {agent: agent_9, tick: 100}
  task_21: {agent: agent_3, tick: 268}
  task_22: {agent: agent_5, tick: 126}
  task_23: {agent: agent_6, tick: 80}
  task_24: {agent: agent_8, tick: 143}
  task_25: {agent: agent_5, tick: 213}
  task_26: {agent: agent_2, tick: 340}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_4, tick: 139}
  task_30: {agent: agent_6, tick: 178}
  task_31: {agent: agent_6, tick: 118}
  task_32: {agent: agent_2, tick: 411}
  task_33: {agent: agent_3, tick: 210}
  task_34: {agent: agent_5, tick: 292}
  task_35: {agent: agent_2, tick: 123}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_4, tick: 240}
  task_38: {agent: agent_0, tick: 113}
  task_39: {agent: agent_6, tick: 292}
  task_40: {agent: agent_9, tick: 188}
  task_41: {agent: agent_3, tick: 97}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_7, tick: 188}
  task_45: {agent: agent_8, tick: 206}
  task_46: {agent: agent_3, tick: 293}
  task_47: {agent: agent_0, tick: 240}
  task_48: {agent: agent_2, tick: 278}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.094313162
