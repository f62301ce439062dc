mission: problem_1
approach: glocal
seed: 113018
makespan_ticks: 517
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 132, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_2, tick: 201, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_6, tick: 430, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 3}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 62}
  task_1: {agent: agent_3, tick: 188}
  task_2: {agent: agent_0, tick: 298}
  task_3: {agent: agent_1, tick: 182}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_1, tick: 296}
  task_6: {agent: agent_6, tick: 425}
  task_7: {agent: agent_4, tick: 235}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_7, tick: 116}
  task_10: {agent: agent_5, tick: 516}
  task_11: {agent: agent_7, tick: 177}
  task_12: {agent: agent_3, tick: 290}
  task_13: {agent: agent_4, tick: 288}
  task_14: {agent: agent_7, tick: 260}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_5, tick: 211}
  task_17: {agent: agent_9, tick: 215}
  task_18: {agent: agent_7, tick: 76}
  task_19: {agent: agent_6, tick: 352}
  task_20: {agent: agent_9, tick: 100}
  task_21: {agent: agent_6, tick: 94}
  task_22: {agent: agent_5, tick: 164}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_5, tick: 77}
  task_25: {agent: agent_7, tick: 289}
  task_26: {agent: agent_2, tick: 178}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_0, tick: 183}
  task_30: {agent: agent_0, tick: 282}
  task_31: {agent: agent_5, tick: 296}
  task_32: {agent: agent_0, tick: 253}
  task_33: {agent: agent_3, tick: 409}
  task_34: {agent: agent_5, tick: 248}
  task_35: {agent: agent_6, tick: 390}
  task_36: {agent: agent_4, tick: 116}
  task_37: {agent: agent_4, tick: 167}
  task_38: {agent: agent_0, tick: 119}
  task_39: {agent: agent_6, tick: 277}
  task_40: {agent: agent_0, tick: 479}
  task_41: {agent: agent_3, tick: 97}
  task_42: {agent: agent_2, tick: 109}
  task_43: {agent: agent_6, tick: 200}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_3, tick: 239}
  task_46: {agent: agent_3, tick: 360}
  task_47: {agent: agent_6, tick: 45}
  task_48: {agent: agent_1, tick: 257}
  task_49: {agent: agent_7, tick: 154}
wall_time_s: 0.08947047
