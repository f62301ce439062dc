mission: problem_1
approach: planner
seed: 113019
makespan_ticks: 497
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 116, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_3, tick: 251, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_2, tick: 343, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 306}
  task_1: {agent: agent_2, tick: 225}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_4, tick: 195}
  task_4: {agent: agent_1, tick: 106}
  task_5: {agent: agent_0, tick: 172}
  task_6: {agent: agent_5, tick: 70}
  task_7: {agent: agent_1, tick: 217}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_2, tick: 330}
  task_11: {agent: agent_8, tick: 97}
  task_12: {agent: agent_2, tick: 107}
  task_13: {agent: agent_5, tick: 166}
  task_14: {agent: agent_8, tick: 215}
  task_15: {agent: agent_6, tick: 89}
  task_16: {agent: agent_3, tick: 159}
  task_17: {agent: agent_9, tick: 446}
  task_18: {agent: agent_7, tick: 107}
  task_19: {agent: agent_7, tick: 321}
  task_20: {agent: agent_2, tick: 203}
  task_21: {agent: agent_6, tick: 407}
  task_22: {agent: agent_5, tick: 487}
  task_23: {agent: agent_1, tick: 313}
  task_24: {agent: agent_5, tick: 399}
  task_25: {agent: agent_8, tick: 245}
  task_26: {agent: agent_0, tick: 333}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_4, tick: 395}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_3, tick: 216}
  task_32: {agent: agent_9, tick: 104}
  task_33: {agent: agent_2, tick: 496}
  task_34: {agent: agent_3, tick: 89}
  task_35: {agent: agent_5, tick: 307}
  task_36: {agent: agent_3, tick: 444}
  task_37: {agent: agent_1, tick: 75}
  task_38: {agent: agent_0, tick: 227}
  task_39: {agent: agent_6, tick: 496}
  task_40: {agent: agent_9, tick: 344}
  task_41: {agent: agent_6, tick: 209}
  task_42: {agent: agent_9, tick: 185}
  task_43: {agent: agent_8, tick: 490}
  task_44: {agent: agent_7, tick: 169}
  task_45: {agent: agent_8, tick: 400}
  task_46: {agent: agent_7, tick: 53}
  task_47: {agent: agent_9, tick: 234}
  task_48: {agent: agent_0, tick: 100}
  task_49: {agent: agent_8, tick: 74}
wall_time_s: 0.354511009
