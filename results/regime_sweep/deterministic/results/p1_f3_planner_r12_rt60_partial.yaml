mission: problem_1
approach: planner
seed: 113012
makespan_ticks: 659
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 131, repaired_by: planner, cause: injected, kind: partial, capability: camera}
  - {agent: agent_2, tick: 340, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 431, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_2, tick: 122}
  task_1: {agent: agent_5, tick: 244}
  task_2: {agent: agent_0, tick: 532}
  task_3: {agent: agent_0, tick: 615}
  task_4: {agent: agent_1, tick: 208}
  task_5: {agent: agent_1, tick: 331}
  task_6: {agent: agent_3, tick: 656}
  task_7: {agent: agent_4, tick: 558}
  task_8: {agent: agent_6, tick: 614}
  task_9: {agent: agent_5, tick: 532}
  task_10: {agent: agent_5, tick: 96}
  task_11: {agent: agent_7, tick: 531}
  task_12: {agent: agent_2, tick: 239}
  task_13: {agent: agent_4, tick: 71}
  task_14: {agent: agent_3, tick: 92}
  task_15: {agent: agent_7, tick: 97}
  task_16: {agent: agent_7, tick: 216}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_7, tick: 648}
  task_19: {agent: agent_8, tick: 241}
  task_20: {agent: agent_2, tick: 76}
  task_21: {agent: agent_6, tick: 533}
  task_22: {agent: agent_3, tick: 277}
  task_23: {agent: agent_6, tick: 80}
  task_24: {agent: agent_8, tick: 299}
  task_25: {agent: agent_7, tick: 263}
  task_26: {agent: agent_4, tick: 282}
  task_27: {agent: agent_3, tick: 530}
  task_28: {agent: agent_1, tick: 127}
  task_29: {agent: agent_0, tick: 223}
  task_30: {agent: agent_2, tick: 277}
  task_31: {agent: agent_7, tick: 563}
  task_32: {agent: agent_0, tick: 293}
  task_33: {agent: agent_5, tick: 319}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 658}
  task_36: {agent: agent_1, tick: 56}
  task_37: {agent: agent_2, tick: 583}
  task_38: {agent: agent_1, tick: 301}
  task_39: {agent: agent_9, tick: 282}
  task_40: {agent: agent_6, tick: 235}
  task_41: {agent: agent_3, tick: 575}
  task_42: {agent: agent_9, tick: 525}
  task_43: {agent: agent_8, tick: 542}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 613}
  task_46: {agent: agent_5, tick: 593}
  task_47: {agent: agent_0, tick: 122}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.334304277
