mission: problem_1
approach: glocal
seed: 111030
makespan_ticks: 353
tick_s: 1.0
failures:
  - {agent: agent_5, tick: 153, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_3, tick: 167}
  task_1: {agent: agent_0, tick: 90}
  task_2: {agent: agent_0, tick: 123}
  task_3: {agent: agent_0, tick: 262}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_3, tick: 114}
  task_6: {agent: agent_3, tick: 343}
  task_7: {agent: agent_1, tick: 306}
  task_8: {agent: agent_3, tick: 225}
  task_9: {agent: agent_7, tick: 341}
  task_10: {agent: agent_2, tick: 120}
  task_11: {agent: agent_5, tick: 113}
  task_12: {agent: agent_3, tick: 274}
  task_13: {agent: agent_4, tick: 181}
  task_14: {agent: agent_7, tick: 150}
  task_15: {agent: agent_7, tick: 71}
  task_16: {agent: agent_7, tick: 225}
  task_17: {agent: agent_2, tick: 352}
  task_18: {agent: agent_6, tick: 187}
  task_19: {agent: agent_8, tick: 239}
  task_20: {agent: agent_6, tick: 78}
  task_21: {agent: agent_6, tick: 293}
  task_22: {agent: agent_2, tick: 98}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_8, tick: 168}
  task_25: {agent: agent_7, tick: 183}
  task_26: {agent: agent_1, tick: 133}
  task_27: {agent: agent_2, tick: 257}
  task_28: {agent: agent_4, tick: 102}
  task_29: {agent: agent_0, tick: 299}
  task_30: {agent: agent_9, tick: 146}
  task_31: {agent: agent_5, tick: 94}
  task_32: {agent: agent_0, tick: 185}
  task_33: {agent: agent_6, tick: 234}
  task_34: {agent: agent_2, tick: 202}
  task_35: {agent: agent_3, tick: 308}
  task_36: {agent: agent_4, tick: 280}
  task_37: {agent: agent_4, tick: 240}
  task_38: {agent: agent_1, tick: 202}
  task_39: {agent: agent_9, tick: 224}
  task_40: {agent: agent_9, tick: 302}
  task_41: {agent: agent_2, tick: 301}
  task_42: {agent: agent_9, tick: 111}
  task_43: {agent: agent_8, tick: 112}
  task_44: {agent: agent_7, tick: 308}
  task_45: {agent: agent_8, tick: 300}
  task_46: {agent: agent_6, tick: 133}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 70}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.095503073
