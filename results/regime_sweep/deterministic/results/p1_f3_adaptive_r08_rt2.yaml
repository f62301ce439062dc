mission: problem_1
approach: adaptive
seed: 113008
makespan_ticks: 487
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 183, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_8, tick: 236, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_5, tick: 362, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 291}
  task_1: {agent: agent_1, tick: 137}
  task_2: {agent: agent_9, tick: 213}
  task_3: {agent: agent_6, tick: 262}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_1, tick: 239}
  task_6: {agent: agent_5, tick: 123}
  task_7: {agent: agent_2, tick: 95}
  task_8: {agent: agent_2, tick: 303}
  task_9: {agent: agent_3, tick: 123}
  task_10: {agent: agent_5, tick: 173}
  task_11: {agent: agent_3, tick: 222}
  task_12: {agent: agent_2, tick: 245}
  task_13: {agent: agent_5, tick: 303}
  task_14: {agent: agent_5, tick: 262}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_7, tick: 138}
  task_17: {agent: agent_9, tick: 299}
  task_18: {agent: agent_7, tick: 248}
  task_19: {agent: agent_7, tick: 486}
  task_20: {agent: agent_9, tick: 100}
  task_21: {agent: agent_6, tick: 315}
  task_22: {agent: agent_5, tick: 233}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_8, tick: 205}
  task_25: {agent: agent_7, tick: 96}
  task_26: {agent: agent_2, tick: 187}
  task_27: {agent: agent_3, tick: 304}
  task_28: {agent: agent_4, tick: 166}
  task_29: {agent: agent_6, tick: 394}
  task_30: {agent: agent_0, tick: 233}
  task_31: {agent: agent_3, tick: 254}
  task_32: {agent: agent_0, tick: 300}
  task_33: {agent: agent_6, tick: 362}
  task_34: {agent: agent_6, tick: 120}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_4, tick: 101}
  task_38: {agent: agent_0, tick: 113}
  task_39: {agent: agent_0, tick: 176}
  task_40: {agent: agent_6, tick: 68}
  task_41: {agent: agent_3, tick: 55}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_8, tick: 150}
  task_44: {agent: agent_3, tick: 157}
  task_45: {agent: agent_5, tick: 58}
  task_46: {agent: agent_7, tick: 292}
  task_47: {agent: agent_9, tick: 163}
  task_48: {agent: agent_1, tick: 200}
  task_49: {agent: agent_3, tick: 199}
wall_time_s: 0.18667273
