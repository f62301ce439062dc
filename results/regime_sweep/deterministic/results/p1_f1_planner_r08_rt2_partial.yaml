mission: problem_1
approach: planner
seed: 111008
makespan_ticks: 354
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 109, repaired_by: planner, cause: injected, kind: partial, capability: camera}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 348}
  task_1: {agent: agent_0, tick: 130}
  task_2: {agent: agent_9, tick: 160}
  task_3: {agent: agent_0, tick: 288}
  task_4: {agent: agent_5, tick: 40}
  task_5: {agent: agent_4, tick: 248}
  task_6: {agent: agent_2, tick: 344}
  task_7: {agent: agent_1, tick: 180}
  task_8: {agent: agent_3, tick: 230}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_3, tick: 69}
  task_11: {agent: agent_8, tick: 256}
  task_12: {agent: agent_3, tick: 173}
  task_13: {agent: agent_2, tick: 274}
  task_14: {agent: agent_6, tick: 341}
  task_15: {agent: agent_5, tick: 232}
  task_16: {agent: agent_6, tick: 152}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_8, tick: 197}
  task_19: {agent: agent_7, tick: 110}
  task_20: {agent: agent_0, tick: 196}
  task_21: {agent: agent_3, tick: 310}
  task_22: {agent: agent_6, tick: 312}
  task_23: {agent: agent_1, tick: 298}
  task_24: {agent: agent_7, tick: 168}
  task_25: {agent: agent_8, tick: 342}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_2, tick: 143}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_3, tick: 350}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_6, tick: 104}
  task_32: {agent: agent_0, tick: 353}
  task_33: {agent: agent_5, tick: 310}
  task_34: {agent: agent_2, tick: 88}
  task_35: {agent: agent_6, tick: 225}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_1, tick: 235}
  task_38: {agent: agent_4, tick: 304}
  task_39: {agent: agent_9, tick: 352}
  task_40: {agent: agent_2, tick: 296}
  task_41: {agent: agent_2, tick: 188}
  task_42: {agent: agent_9, tick: 283}
  task_43: {agent: agent_5, tick: 108}
  task_44: {agent: agent_5, tick: 161}
  task_45: {agent: agent_7, tick: 347}
  task_46: {agent: agent_5, tick: 345}
  task_47: {agent: agent_9, tick: 223}
  task_48: {agent: agent_4, tick: 209}
  task_49: {agent: agent_7, tick: 244}
wall_time_s: 0.176224248
