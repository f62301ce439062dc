mission: problem_1
approach: adaptive
seed: 111015
makespan_ticks: 398
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 85, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 342}
  task_1: {agent: agent_5, tick: 270}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_4, tick: 368}
  task_4: {agent: agent_1, tick: 393}
  task_5: {agent: agent_0, tick: 290}
  task_6: {agent: agent_6, tick: 310}
  task_7: {agent: agent_0, tick: 211}
  task_8: {agent: agent_5, tick: 248}
  task_9: {agent: agent_3, tick: 172}
  task_10: {agent: agent_5, tick: 394}
  task_11: {agent: agent_3, tick: 81}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_8, tick: 310}
  task_15: {agent: agent_8, tick: 80}
  task_16: {agent: agent_3, tick: 389}
  task_17: {agent: agent_9, tick: 342}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_8, tick: 237}
  task_20: {agent: agent_0, tick: 74}
  task_21: {agent: agent_6, tick: 214}
  task_22: {agent: agent_6, tick: 389}
  task_23: {agent: agent_4, tick: 39}
  task_24: {agent: agent_5, tick: 338}
  task_25: {agent: agent_8, tick: 340}
  task_26: {agent: agent_5, tick: 192}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_4, tick: 186}
  task_29: {agent: agent_1, tick: 350}
  task_30: {agent: agent_6, tick: 260}
  task_31: {agent: agent_3, tick: 304}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_6, tick: 155}
  task_34: {agent: agent_3, tick: 255}
  task_35: {agent: agent_2, tick: 84}
  task_36: {agent: agent_1, tick: 163}
  task_37: {agent: agent_4, tick: 253}
  task_38: {agent: agent_1, tick: 285}
  task_39: {agent: agent_0, tick: 397}
  task_40: {agent: agent_9, tick: 397}
  task_41: {agent: agent_3, tick: 348}
  task_42: {agent: agent_9, tick: 181}
  task_43: {agent: agent_7, tick: 331}
  task_44: {agent: agent_7, tick: 252}
  task_45: {agent: agent_7, tick: 79}
  task_46: {agent: agent_7, tick: 190}
  task_47: {agent: agent_9, tick: 230}
  task_48: {agent: agent_5, tick: 63}
  task_49: {agent: agent_7, tick: 389}
wall_time_s: 0.619520618
