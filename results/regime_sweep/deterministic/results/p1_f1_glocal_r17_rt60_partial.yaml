mission: problem_1
approach: glocal
seed: 111017
makespan_ticks: 423
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 227, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 257}
  task_1: {agent: agent_1, tick: 130}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_2, tick: 192}
  task_4: {agent: agent_6, tick: 108}
  task_5: {agent: agent_4, tick: 157}
  task_6: {agent: agent_6, tick: 373}
  task_7: {agent: agent_1, tick: 219}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_7, tick: 59}
  task_10: {agent: agent_6, tick: 422}
  task_11: {agent: agent_8, tick: 335}
  task_12: {agent: agent_6, tick: 304}
  task_13: {agent: agent_1, tick: 326}
  task_14: {agent: agent_7, tick: 217}
  task_15: {agent: agent_6, tick: 100}
  task_16: {agent: agent_5, tick: 172}
  task_17: {agent: agent_0, tick: 97}
  task_18: {agent: agent_7, tick: 106}
  task_19: {agent: agent_8, tick: 163}
  task_20: {agent: agent_0, tick: 288}
  task_21: {agent: agent_2, tick: 122}
  task_22: {agent: agent_2, tick: 334}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_8, tick: 92}
  task_25: {agent: agent_5, tick: 335}
  task_26: {agent: agent_4, tick: 112}
  task_27: {agent: agent_5, tick: 236}
  task_28: {agent: agent_6, tick: 161}
  task_29: {agent: agent_3, tick: 137}
  task_30: {agent: agent_2, tick: 229}
  task_31: {agent: agent_8, tick: 270}
  task_32: {agent: agent_0, tick: 193}
  task_33: {agent: agent_3, tick: 185}
  task_34: {agent: agent_5, tick: 274}
  task_35: {agent: agent_6, tick: 338}
  task_36: {agent: agent_5, tick: 145}
  task_37: {agent: agent_1, tick: 274}
  task_38: {agent: agent_4, tick: 213}
  task_39: {agent: agent_9, tick: 167}
  task_40: {agent: agent_9, tick: 65}
  task_41: {agent: agent_3, tick: 55}
  task_42: {agent: agent_0, tick: 338}
  task_43: {agent: agent_6, tick: 243}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 321}
  task_46: {agent: agent_3, tick: 219}
  task_47: {agent: agent_2, tick: 72}
  task_48: {agent: agent_4, tick: 333}
  task_49: {agent: agent_8, tick: 312}
wall_time_s: 0.088915268
