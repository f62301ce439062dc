mission: problem_1
approach: planner
seed: 111007
makespan_ticks: 371
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 81, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 155}
  task_1: {agent: agent_4, tick: 324}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_1, tick: 161}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_0, tick: 126}
  task_6: {agent: agent_5, tick: 185}
  task_7: {agent: agent_1, tick: 266}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_6, tick: 256}
  task_10: {agent: agent_2, tick: 370}
  task_11: {agent: agent_7, tick: 290}
  task_12: {agent: agent_5, tick: 247}
  task_13: {agent: agent_1, tick: 367}
  task_14: {agent: agent_8, tick: 370}
  task_15: {agent: agent_3, tick: 235}
  task_16: {agent: agent_7, tick: 365}
  task_17: {agent: agent_2, tick: 223}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_8, tick: 168}
  task_20: {agent: agent_0, tick: 278}
  task_21: {agent: agent_6, tick: 176}
  task_22: {agent: agent_2, tick: 349}
  task_23: {agent: agent_2, tick: 184}
  task_24: {agent: agent_7, tick: 137}
  task_25: {agent: agent_8, tick: 333}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_3, tick: 287}
  task_29: {agent: agent_6, tick: 216}
  task_30: {agent: agent_0, tick: 363}
  task_31: {agent: agent_7, tick: 322}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 366}
  task_34: {agent: agent_3, tick: 122}
  task_35: {agent: agent_5, tick: 150}
  task_36: {agent: agent_1, tick: 319}
  task_37: {agent: agent_6, tick: 366}
  task_38: {agent: agent_4, tick: 294}
  task_39: {agent: agent_0, tick: 197}
  task_40: {agent: agent_6, tick: 317}
  task_41: {agent: agent_3, tick: 353}
  task_42: {agent: agent_0, tick: 328}
  task_43: {agent: agent_8, tick: 258}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 200}
  task_46: {agent: agent_5, tick: 317}
  task_47: {agent: agent_6, tick: 127}
  task_48: {agent: agent_4, tick: 230}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.223062748
