mission: problem_1
approach: planner
seed: 111007
makespan_ticks: 401
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 81, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 188}
  task_1: {agent: agent_0, tick: 169}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_4, tick: 390}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_4, tick: 180}
  task_6: {agent: agent_3, tick: 218}
  task_7: {agent: agent_1, tick: 320}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 260}
  task_10: {agent: agent_5, tick: 395}
  task_11: {agent: agent_6, tick: 353}
  task_12: {agent: agent_3, tick: 280}
  task_13: {agent: agent_1, tick: 373}
  task_14: {agent: agent_8, tick: 400}
  task_15: {agent: agent_7, tick: 381}
  task_16: {agent: agent_7, tick: 269}
  task_17: {agent: agent_6, tick: 400}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_5, tick: 279}
  task_20: {agent: agent_9, tick: 302}
  task_21: {agent: agent_6, tick: 191}
  task_22: {agent: agent_5, tick: 374}
  task_23: {agent: agent_0, tick: 396}
  task_24: {agent: agent_8, tick: 182}
  task_25: {agent: agent_8, tick: 363}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_0, tick: 265}
  task_29: {agent: agent_4, tick: 308}
  task_30: {agent: agent_0, tick: 199}
  task_31: {agent: agent_6, tick: 334}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 238}
  task_34: {agent: agent_2, tick: 343}
  task_35: {agent: agent_2, tick: 217}
  task_36: {agent: agent_0, tick: 333}
  task_37: {agent: agent_2, tick: 283}
  task_38: {agent: agent_1, tick: 216}
  task_39: {agent: agent_9, tick: 220}
  task_40: {agent: agent_0, tick: 305}
  task_41: {agent: agent_2, tick: 399}
  task_42: {agent: agent_9, tick: 352}
  task_43: {agent: agent_7, tick: 211}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_3, tick: 327}
  task_46: {agent: agent_3, tick: 390}
  task_47: {agent: agent_9, tick: 400}
  task_48: {agent: agent_4, tick: 254}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.182933172
