mission: problem_1
approach: planner
seed: 112017
makespan_ticks: 450
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 81, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_7, tick: 171, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 393}
  task_1: {agent: agent_4, tick: 298}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_4, tick: 260}
  task_4: {agent: agent_6, tick: 255}
  task_5: {agent: agent_5, tick: 150}
  task_6: {agent: agent_5, tick: 359}
  task_7: {agent: agent_1, tick: 343}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_3, tick: 305}
  task_10: {agent: agent_6, tick: 413}
  task_11: {agent: agent_3, tick: 253}
  task_12: {agent: agent_5, tick: 309}
  task_13: {agent: agent_4, tick: 389}
  task_14: {agent: agent_6, tick: 385}
  task_15: {agent: agent_6, tick: 247}
  task_16: {agent: agent_3, tick: 203}
  task_17: {agent: agent_9, tick: 408}
  task_18: {agent: agent_3, tick: 351}
  task_19: {agent: agent_8, tick: 389}
  task_20: {agent: agent_0, tick: 347}
  task_21: {agent: agent_5, tick: 223}
  task_22: {agent: agent_5, tick: 438}
  task_23: {agent: agent_1, tick: 421}
  task_24: {agent: agent_8, tick: 318}
  task_25: {agent: agent_6, tick: 446}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 131}
  task_28: {agent: agent_4, tick: 153}
  task_29: {agent: agent_1, tick: 225}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_8, tick: 153}
  task_32: {agent: agent_0, tick: 252}
  task_33: {agent: agent_3, tick: 398}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_4, tick: 433}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_1, tick: 147}
  task_39: {agent: agent_0, tick: 447}
  task_40: {agent: agent_9, tick: 324}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_9, tick: 133}
  task_43: {agent: agent_8, tick: 262}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 449}
  task_46: {agent: agent_3, tick: 433}
  task_47: {agent: agent_9, tick: 236}
  task_48: {agent: agent_0, tick: 146}
  task_49: {agent: agent_6, tick: 299}
wall_time_s: 0.258849842
