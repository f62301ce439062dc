mission: problem_1
approach: agents
seed: 111020
makespan_ticks: 420
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 203, repaired_by: agents, cause: injected, kind: partial, capability: gripper}
replans: {planner: 0, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 134}
  task_1: {agent: agent_5, tick: 84}
  task_2: {agent: agent_0, tick: 185}
  task_3: {agent: agent_6, tick: 122}
  task_4: {agent: agent_0, tick: 200}
  task_5: {agent: agent_5, tick: 220}
  task_6: {agent: agent_2, tick: 242}
  task_7: {agent: agent_2, tick: 293}
  task_8: {agent: agent_2, tick: 59}
  task_9: {agent: agent_8, tick: 36}
  task_10: {agent: agent_2, tick: 393}
  task_11: {agent: agent_8, tick: 98}
  task_12: {agent: agent_2, tick: 173}
  task_13: {agent: agent_3, tick: 257}
  task_14: {agent: agent_3, tick: 288}
  task_15: {agent: agent_7, tick: 156}
  task_16: {agent: agent_3, tick: 197}
  task_17: {agent: agent_9, tick: 140}
  task_18: {agent: agent_7, tick: 238}
  task_19: {agent: agent_5, tick: 419}
  task_20: {agent: agent_0, tick: 75}
  task_21: {agent: agent_6, tick: 175}
  task_22: {agent: agent_2, tick: 372}
  task_23: {agent: agent_4, tick: 206}
  task_24: {agent: agent_5, tick: 348}
  task_25: {agent: agent_3, tick: 318}
  task_26: {agent: agent_0, tick: 146}
  task_27: {agent: agent_3, tick: 53}
  task_28: {agent: agent_4, tick: 167}
  task_29: {agent: agent_6, tick: 304}
  task_30: {agent: agent_0, tick: 169}
  task_31: {agent: agent_3, tick: 87}
  task_32: {agent: agent_9, tick: 57}
  task_33: {agent: agent_6, tick: 271}
  task_34: {agent: agent_3, tick: 173}
  task_35: {agent: agent_2, tick: 207}
  task_36: {agent: agent_4, tick: 51}
  task_37: {agent: agent_4, tick: 102}
  task_38: {agent: agent_5, tick: 191}
  task_39: {agent: agent_2, tick: 116}
  task_40: {agent: agent_0, tick: 245}
  task_41: {agent: agent_3, tick: 131}
  task_42: {agent: agent_6, tick: 43}
  task_43: {agent: agent_7, tick: 78}
  task_44: {agent: agent_7, tick: 189}
  task_45: {agent: agent_5, tick: 280}
  task_46: {agent: agent_6, tick: 200}
  task_47: {agent: agent_6, tick: 226}
  task_48: {agent: agent_5, tick: 64}
  task_49: {agent: agent_8, tick: 75}
wall_time_s: 0.0018164
