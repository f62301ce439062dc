mission: problem_1
approach: glocal
seed: 113014
makespan_ticks: 500
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 195, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_5, tick: 298, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_2, tick: 373, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 3}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_6, tick: 281}
  task_1: {agent: agent_4, tick: 267}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_4, tick: 169}
  task_4: {agent: agent_4, tick: 78}
  task_5: {agent: agent_1, tick: 280}
  task_6: {agent: agent_5, tick: 230}
  task_7: {agent: agent_1, tick: 150}
  task_8: {agent: agent_5, tick: 122}
  task_9: {agent: agent_7, tick: 36}
  task_10: {agent: agent_3, tick: 175}
  task_11: {agent: agent_8, tick: 203}
  task_12: {agent: agent_5, tick: 171}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_8, tick: 385}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_3, tick: 96}
  task_17: {agent: agent_2, tick: 139}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_7, tick: 223}
  task_20: {agent: agent_9, tick: 167}
  task_21: {agent: agent_6, tick: 210}
  task_22: {agent: agent_6, tick: 499}
  task_23: {agent: agent_2, tick: 156}
  task_24: {agent: agent_7, tick: 152}
  task_25: {agent: agent_3, tick: 143}
  task_26: {agent: agent_4, tick: 246}
  task_27: {agent: agent_2, tick: 220}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_6, tick: 76}
  task_30: {agent: agent_0, tick: 147}
  task_31: {agent: agent_8, tick: 235}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 123}
  task_34: {agent: agent_2, tick: 257}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_0, tick: 260}
  task_37: {agent: agent_0, tick: 214}
  task_38: {agent: agent_1, tick: 251}
  task_39: {agent: agent_9, tick: 221}
  task_40: {agent: agent_0, tick: 231}
  task_41: {agent: agent_3, tick: 55}
  task_42: {agent: agent_0, tick: 112}
  task_43: {agent: agent_8, tick: 150}
  task_44: {agent: agent_7, tick: 70}
  task_45: {agent: agent_7, tick: 284}
  task_46: {agent: agent_5, tick: 39}
  task_47: {agent: agent_6, tick: 161}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 277}
wall_time_s: 0.136070597
