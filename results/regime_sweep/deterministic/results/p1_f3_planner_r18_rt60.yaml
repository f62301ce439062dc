mission: problem_1
approach: planner
seed: 113018
makespan_ticks: 582
tick_s: 1.0
failures:
  - {agent: agent_8, tick: 132, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_2, tick: 328, repaired_by: planner, cause: injected, kind: full}
  - {agent: agent_6, tick: 435, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 62}
  task_1: {agent: agent_0, tick: 222}
  task_2: {agent: agent_0, tick: 324}
  task_3: {agent: agent_1, tick: 554}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_2, tick: 323}
  task_6: {agent: agent_3, tick: 303}
  task_7: {agent: agent_4, tick: 259}
  task_8: {agent: agent_2, tick: 58}
  task_9: {agent: agent_7, tick: 116}
  task_10: {agent: agent_5, tick: 308}
  task_11: {agent: agent_7, tick: 235}
  task_12: {agent: agent_6, tick: 280}
  task_13: {agent: agent_4, tick: 423}
  task_14: {agent: agent_5, tick: 415}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_7, tick: 310}
  task_17: {agent: agent_9, tick: 273}
  task_18: {agent: agent_7, tick: 76}
  task_19: {agent: agent_7, tick: 555}
  task_20: {agent: agent_9, tick: 100}
  task_21: {agent: agent_6, tick: 94}
  task_22: {agent: agent_5, tick: 241}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_5, tick: 77}
  task_25: {agent: agent_5, tick: 276}
  task_26: {agent: agent_0, tick: 285}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_0, tick: 580}
  task_30: {agent: agent_0, tick: 308}
  task_31: {agent: agent_7, tick: 267}
  task_32: {agent: agent_0, tick: 542}
  task_33: {agent: agent_3, tick: 581}
  task_34: {agent: agent_5, tick: 540}
  task_35: {agent: agent_6, tick: 229}
  task_36: {agent: agent_4, tick: 116}
  task_37: {agent: agent_4, tick: 313}
  task_38: {agent: agent_0, tick: 119}
  task_39: {agent: agent_2, tick: 260}
  task_40: {agent: agent_9, tick: 503}
  task_41: {agent: agent_3, tick: 97}
  task_42: {agent: agent_2, tick: 109}
  task_43: {agent: agent_3, tick: 263}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_6, tick: 328}
  task_46: {agent: agent_3, tick: 533}
  task_47: {agent: agent_6, tick: 45}
  task_48: {agent: agent_1, tick: 267}
  task_49: {agent: agent_7, tick: 212}
wall_time_s: 0.319940978
