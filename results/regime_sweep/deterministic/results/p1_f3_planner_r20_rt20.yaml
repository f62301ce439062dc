mission: problem_1
approach: planner
seed: 113020
makespan_ticks: 517
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 76, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 161, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_1, tick: 347, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 300}
  task_1: {agent: agent_3, tick: 380}
  task_2: {agent: agent_0, tick: 154}
  task_3: {agent: agent_0, tick: 321}
  task_4: {agent: agent_1, tick: 305}
  task_5: {agent: agent_4, tick: 504}
  task_6: {agent: agent_5, tick: 389}
  task_7: {agent: agent_5, tick: 265}
  task_8: {agent: agent_3, tick: 432}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_5, tick: 153}
  task_11: {agent: agent_8, tick: 76}
  task_12: {agent: agent_5, tick: 66}
  task_13: {agent: agent_5, tick: 443}
  task_14: {agent: agent_6, tick: 435}
  task_15: {agent: agent_7, tick: 439}
  task_16: {agent: agent_7, tick: 242}
  task_17: {agent: agent_9, tick: 426}
  task_18: {agent: agent_3, tick: 299}
  task_19: {agent: agent_3, tick: 515}
  task_20: {agent: agent_0, tick: 445}
  task_21: {agent: agent_3, tick: 158}
  task_22: {agent: agent_2, tick: 145}
  task_23: {agent: agent_1, tick: 220}
  task_24: {agent: agent_5, tick: 332}
  task_25: {agent: agent_6, tick: 464}
  task_26: {agent: agent_0, tick: 516}
  task_27: {agent: agent_6, tick: 258}
  task_28: {agent: agent_1, tick: 282}
  task_29: {agent: agent_1, tick: 111}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_6, tick: 333}
  task_32: {agent: agent_0, tick: 245}
  task_33: {agent: agent_3, tick: 255}
  task_34: {agent: agent_6, tick: 202}
  task_35: {agent: agent_5, tick: 294}
  task_36: {agent: agent_0, tick: 73}
  task_37: {agent: agent_5, tick: 502}
  task_38: {agent: agent_4, tick: 256}
  task_39: {agent: agent_9, tick: 272}
  task_40: {agent: agent_0, tick: 101}
  task_41: {agent: agent_6, tick: 302}
  task_42: {agent: agent_9, tick: 66}
  task_43: {agent: agent_7, tick: 343}
  task_44: {agent: agent_7, tick: 472}
  task_45: {agent: agent_7, tick: 127}
  task_46: {agent: agent_3, tick: 207}
  task_47: {agent: agent_9, tick: 132}
  task_48: {agent: agent_4, tick: 465}
  task_49: {agent: agent_7, tick: 514}
wall_time_s: 0.337399631
