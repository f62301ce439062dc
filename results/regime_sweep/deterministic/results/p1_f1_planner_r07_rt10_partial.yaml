mission: problem_1
approach: planner
seed: 111007
makespan_ticks: 351
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 81, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 138}
  task_1: {agent: agent_0, tick: 119}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_4, tick: 340}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_4, tick: 130}
  task_6: {agent: agent_3, tick: 168}
  task_7: {agent: agent_1, tick: 270}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 210}
  task_10: {agent: agent_5, tick: 345}
  task_11: {agent: agent_6, tick: 303}
  task_12: {agent: agent_3, tick: 230}
  task_13: {agent: agent_1, tick: 323}
  task_14: {agent: agent_8, tick: 350}
  task_15: {agent: agent_7, tick: 331}
  task_16: {agent: agent_7, tick: 219}
  task_17: {agent: agent_6, tick: 350}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_5, tick: 229}
  task_20: {agent: agent_9, tick: 252}
  task_21: {agent: agent_6, tick: 141}
  task_22: {agent: agent_5, tick: 324}
  task_23: {agent: agent_0, tick: 346}
  task_24: {agent: agent_8, tick: 132}
  task_25: {agent: agent_8, tick: 313}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_0, tick: 215}
  task_29: {agent: agent_4, tick: 258}
  task_30: {agent: agent_0, tick: 149}
  task_31: {agent: agent_6, tick: 284}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 188}
  task_34: {agent: agent_2, tick: 293}
  task_35: {agent: agent_2, tick: 167}
  task_36: {agent: agent_0, tick: 283}
  task_37: {agent: agent_2, tick: 233}
  task_38: {agent: agent_1, tick: 166}
  task_39: {agent: agent_9, tick: 170}
  task_40: {agent: agent_0, tick: 255}
  task_41: {agent: agent_2, tick: 349}
  task_42: {agent: agent_9, tick: 302}
  task_43: {agent: agent_7, tick: 161}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_3, tick: 277}
  task_46: {agent: agent_3, tick: 340}
  task_47: {agent: agent_9, tick: 350}
  task_48: {agent: agent_4, tick: 204}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.187133843
