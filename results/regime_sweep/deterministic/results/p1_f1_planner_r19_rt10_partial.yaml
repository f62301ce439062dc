mission: problem_1
approach: planner
seed: 111019
makespan_ticks: 343
tick_s: 1.0
failures:
  - {agent: agent_6, tick: 152, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 216}
  task_1: {agent: agent_1, tick: 147}
  task_2: {agent: agent_0, tick: 341}
  task_3: {agent: agent_3, tick: 323}
  task_4: {agent: agent_4, tick: 124}
  task_5: {agent: agent_1, tick: 254}
  task_6: {agent: agent_2, tick: 43}
  task_7: {agent: agent_2, tick: 275}
  task_8: {agent: agent_6, tick: 64}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_2, tick: 143}
  task_11: {agent: agent_7, tick: 47}
  task_12: {agent: agent_2, tick: 337}
  task_13: {agent: agent_5, tick: 99}
  task_14: {agent: agent_5, tick: 130}
  task_15: {agent: agent_8, tick: 273}
  task_16: {agent: agent_7, tick: 122}
  task_17: {agent: agent_0, tick: 281}
  task_18: {agent: agent_8, tick: 150}
  task_19: {agent: agent_7, tick: 295}
  task_20: {agent: agent_0, tick: 74}
  task_21: {agent: agent_5, tick: 326}
  task_22: {agent: agent_2, tick: 122}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_7, tick: 224}
  task_25: {agent: agent_5, tick: 175}
  task_26: {agent: agent_1, tick: 126}
  task_27: {agent: agent_6, tick: 316}
  task_28: {agent: agent_4, tick: 102}
  task_29: {agent: agent_3, tick: 194}
  task_30: {agent: agent_9, tick: 338}
  task_31: {agent: agent_7, tick: 79}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_3, tick: 242}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_6, tick: 215}
  task_36: {agent: agent_4, tick: 248}
  task_37: {agent: agent_4, tick: 299}
  task_38: {agent: agent_0, tick: 138}
  task_39: {agent: agent_9, tick: 230}
  task_40: {agent: agent_2, tick: 200}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_9, tick: 303}
  task_43: {agent: agent_8, tick: 342}
  task_44: {agent: agent_8, tick: 202}
  task_45: {agent: agent_6, tick: 111}
  task_46: {agent: agent_8, tick: 96}
  task_47: {agent: agent_9, tick: 112}
  task_48: {agent: agent_1, tick: 328}
  task_49: {agent: agent_3, tick: 133}
wall_time_s: 0.170042083
