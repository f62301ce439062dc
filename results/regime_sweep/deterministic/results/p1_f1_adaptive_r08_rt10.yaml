mission: problem_1
approach: adaptive
seed: 111008
makespan_ticks: 410
tick_s: 1.0
failures:
  - {agent: agent_4, tick: 109, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 1}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 287}
  task_1: {agent: agent_0, tick: 146}
  task_2: {agent: agent_9, tick: 190}
  task_3: {agent: agent_1, tick: 322}
  task_4: {agent: agent_5, tick: 40}
  task_5: {agent: agent_0, tick: 187}
  task_6: {agent: agent_3, tick: 129}
  task_7: {agent: agent_3, tick: 181}
  task_8: {agent: agent_6, tick: 324}
  task_9: {agent: agent_8, tick: 35}
  task_10: {agent: agent_3, tick: 69}
  task_11: {agent: agent_7, tick: 201}
  task_12: {agent: agent_5, tick: 169}
  task_13: {agent: agent_1, tick: 148}
  task_14: {agent: agent_7, tick: 302}
  task_15: {agent: agent_8, tick: 240}
  task_16: {agent: agent_7, tick: 251}
  task_17: {agent: agent_9, tick: 84}
  task_18: {agent: agent_8, tick: 300}
  task_19: {agent: agent_7, tick: 110}
  task_20: {agent: agent_0, tick: 354}
  task_21: {agent: agent_2, tick: 295}
  task_22: {agent: agent_5, tick: 325}
  task_23: {agent: agent_2, tick: 181}
  task_24: {agent: agent_3, tick: 248}
  task_25: {agent: agent_5, tick: 254}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_2, tick: 143}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_3, tick: 409}
  task_30: {agent: agent_6, tick: 31}
  task_31: {agent: agent_6, tick: 104}
  task_32: {agent: agent_9, tick: 252}
  task_33: {agent: agent_3, tick: 376}
  task_34: {agent: agent_2, tick: 88}
  task_35: {agent: agent_3, tick: 210}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_1, tick: 207}
  task_38: {agent: agent_0, tick: 243}
  task_39: {agent: agent_0, tick: 409}
  task_40: {agent: agent_9, tick: 138}
  task_41: {agent: agent_6, tick: 148}
  task_42: {agent: agent_9, tick: 315}
  task_43: {agent: agent_5, tick: 108}
  task_44: {agent: agent_6, tick: 242}
  task_45: {agent: agent_8, tick: 131}
  task_46: {agent: agent_3, tick: 328}
  task_47: {agent: agent_2, tick: 324}
  task_48: {agent: agent_0, tick: 126}
  task_49: {agent: agent_6, tick: 199}
wall_time_s: 0.091217067
