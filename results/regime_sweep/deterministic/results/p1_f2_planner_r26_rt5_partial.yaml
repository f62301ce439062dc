mission: problem_1
approach: planner
seed: 112026
makespan_ticks: 410
tick_s: 1.0
failures:
  - {agent: agent_0, tick: 85, repaired_by: planner, cause: injected, kind: partial, capability: gripper}
  - {agent: agent_5, tick: 260, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 2, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_5, tick: 85}
  task_1: {agent: agent_0, tick: 143}
  task_2: {agent: agent_2, tick: 60}
  task_3: {agent: agent_4, tick: 223}
  task_4: {agent: agent_2, tick: 41}
  task_5: {agent: agent_5, tick: 33}
  task_6: {agent: agent_5, tick: 198}
  task_7: {agent: agent_0, tick: 232}
  task_8: {agent: agent_2, tick: 308}
  task_9: {agent: agent_8, tick: 122}
  task_10: {agent: agent_3, tick: 346}
  task_11: {agent: agent_6, tick: 234}
  task_12: {agent: agent_2, tick: 357}
  task_13: {agent: agent_4, tick: 333}
  task_14: {agent: agent_3, tick: 206}
  task_15: {agent: agent_7, tick: 324}
  task_16: {agent: agent_7, tick: 71}
  task_17: {agent: agent_9, tick: 394}
  task_18: {agent: agent_8, tick: 169}
  task_19: {agent: agent_8, tick: 342}
  task_20: {agent: agent_9, tick: 245}
  task_21: {agent: agent_6, tick: 59}
  task_22: {agent: agent_3, tick: 324}
  task_23: {agent: agent_1, tick: 42}
  task_24: {agent: agent_5, tick: 163}
  task_25: {agent: agent_3, tick: 235}
  task_26: {agent: agent_0, tick: 377}
  task_27: {agent: agent_2, tick: 179}
  task_28: {agent: agent_4, tick: 55}
  task_29: {agent: agent_4, tick: 142}
  task_30: {agent: agent_2, tick: 23}
  task_31: {agent: agent_8, tick: 47}
  task_32: {agent: agent_0, tick: 72}
  task_33: {agent: agent_6, tick: 159}
  task_34: {agent: agent_6, tick: 343}
  task_35: {agent: agent_3, tick: 144}
  task_36: {agent: agent_5, tick: 299}
  task_37: {agent: agent_5, tick: 253}
  task_38: {agent: agent_1, tick: 200}
  task_39: {agent: agent_2, tick: 409}
  task_40: {agent: agent_9, tick: 65}
  task_41: {agent: agent_6, tick: 300}
  task_42: {agent: agent_9, tick: 173}
  task_43: {agent: agent_7, tick: 194}
  task_44: {agent: agent_5, tick: 406}
  task_45: {agent: agent_8, tick: 260}
  task_46: {agent: agent_6, tick: 84}
  task_47: {agent: agent_6, tick: 113}
  task_48: {agent: agent_1, tick: 321}
  task_49: {agent: agent_5, tick: 362}
wall_time_s: 0.251559616
