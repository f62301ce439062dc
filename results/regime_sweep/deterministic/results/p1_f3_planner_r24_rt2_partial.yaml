mission: problem_1
approach: planner
seed: 113024
makespan_ticks: 436
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 199, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_3, tick: 296, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_5, tick: 377, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 423}
  task_1: {agent: agent_0, tick: 162}
  task_2: {agent: agent_0, tick: 23}
  task_3: {agent: agent_4, tick: 285}
  task_4: {agent: agent_0, tick: 106}
  task_5: {agent: agent_2, tick: 175}
  task_6: {agent: agent_6, tick: 69}
  task_7: {agent: agent_4, tick: 171}
  task_8: {agent: agent_5, tick: 120}
  task_9: {agent: agent_8, tick: 180}
  task_10: {agent: agent_2, tick: 435}
  task_11: {agent: agent_3, tick: 40}
  task_12: {agent: agent_5, tick: 169}
  task_13: {agent: agent_4, tick: 98}
  task_14: {agent: agent_7, tick: 305}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_6, tick: 128}
  task_17: {agent: agent_9, tick: 279}
  task_18: {agent: agent_8, tick: 140}
  task_19: {agent: agent_7, tick: 232}
  task_20: {agent: agent_9, tick: 435}
  task_21: {agent: agent_2, tick: 239}
  task_22: {agent: agent_2, tick: 413}
  task_23: {agent: agent_3, tick: 108}
  task_24: {agent: agent_7, tick: 161}
  task_25: {agent: agent_6, tick: 175}
  task_26: {agent: agent_0, tick: 272}
  task_27: {agent: agent_3, tick: 196}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_2, tick: 68}
  task_30: {agent: agent_0, tick: 129}
  task_31: {agent: agent_3, tick: 145}
  task_32: {agent: agent_0, tick: 84}
  task_33: {agent: agent_5, tick: 306}
  task_34: {agent: agent_6, tick: 267}
  task_35: {agent: agent_5, tick: 203}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_1, tick: 135}
  task_38: {agent: agent_1, tick: 270}
  task_39: {agent: agent_9, tick: 143}
  task_40: {agent: agent_6, tick: 100}
  task_41: {agent: agent_6, tick: 323}
  task_42: {agent: agent_2, tick: 143}
  task_43: {agent: agent_7, tick: 105}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_5, tick: 422}
  task_46: {agent: agent_8, tick: 250}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_3, tick: 74}
wall_time_s: 0.336072525
