mission: problem_1
approach: adaptive
seed: 113017
makespan_ticks: 385
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 146, repaired_by: agents, cause: injected, kind: partial, capability: camera}
  - {agent: agent_0, tick: 282, repaired_by: agents, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_6, tick: 337, repaired_by: agents, cause: injected, kind: partial, capability: sonar}
replans: {planner: 0, agents: 3}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_6, tick: 217}
  task_1: {agent: agent_1, tick: 130}
  task_2: {agent: agent_9, tick: 191}
  task_3: {agent: agent_1, tick: 214}
  task_4: {agent: agent_0, tick: 197}
  task_5: {agent: agent_0, tick: 52}
  task_6: {agent: agent_2, tick: 120}
  task_7: {agent: agent_4, tick: 267}
  task_8: {agent: agent_5, tick: 220}
  task_9: {agent: agent_7, tick: 318}
  task_10: {agent: agent_3, tick: 235}
  task_11: {agent: agent_8, tick: 286}
  task_12: {agent: agent_5, tick: 163}
  task_13: {agent: agent_1, tick: 318}
  task_14: {agent: agent_8, tick: 175}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_7, tick: 132}
  task_17: {agent: agent_9, tick: 322}
  task_18: {agent: agent_7, tick: 242}
  task_19: {agent: agent_6, tick: 103}
  task_20: {agent: agent_9, tick: 151}
  task_21: {agent: agent_5, tick: 300}
  task_22: {agent: agent_3, tick: 294}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_3, tick: 98}
  task_25: {agent: agent_8, tick: 204}
  task_26: {agent: agent_4, tick: 181}
  task_27: {agent: agent_2, tick: 311}
  task_28: {agent: agent_0, tick: 250}
  task_29: {agent: agent_0, tick: 154}
  task_30: {agent: agent_2, tick: 69}
  task_31: {agent: agent_8, tick: 47}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 384}
  task_34: {agent: agent_2, tick: 256}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_4, tick: 361}
  task_37: {agent: agent_4, tick: 321}
  task_38: {agent: agent_5, tick: 60}
  task_39: {agent: agent_6, tick: 157}
  task_40: {agent: agent_9, tick: 239}
  task_41: {agent: agent_2, tick: 214}
  task_42: {agent: agent_0, tick: 98}
  task_43: {agent: agent_3, tick: 169}
  task_44: {agent: agent_7, tick: 285}
  task_45: {agent: agent_5, tick: 112}
  task_46: {agent: agent_6, tick: 269}
  task_47: {agent: agent_6, tick: 295}
  task_48: {agent: agent_4, tick: 118}
  task_49: {agent: agent_8, tick: 89}
wall_time_s: 0.090072422
