mission: problem_1
approach: planner
seed: 111007
makespan_ticks: 353
tick_s: 1.0
failures:
  - {agent: agent_9, tick: 81, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 137}
  task_1: {agent: agent_4, tick: 306}
  task_2: {agent: agent_9, tick: 80}
  task_3: {agent: agent_1, tick: 143}
  task_4: {agent: agent_1, tick: 52}
  task_5: {agent: agent_0, tick: 108}
  task_6: {agent: agent_5, tick: 167}
  task_7: {agent: agent_1, tick: 248}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_6, tick: 238}
  task_10: {agent: agent_2, tick: 352}
  task_11: {agent: agent_7, tick: 260}
  task_12: {agent: agent_5, tick: 229}
  task_13: {agent: agent_1, tick: 349}
  task_14: {agent: agent_8, tick: 352}
  task_15: {agent: agent_3, tick: 202}
  task_16: {agent: agent_7, tick: 336}
  task_17: {agent: agent_2, tick: 205}
  task_18: {agent: agent_6, tick: 55}
  task_19: {agent: agent_8, tick: 150}
  task_20: {agent: agent_0, tick: 260}
  task_21: {agent: agent_6, tick: 158}
  task_22: {agent: agent_2, tick: 331}
  task_23: {agent: agent_2, tick: 166}
  task_24: {agent: agent_7, tick: 108}
  task_25: {agent: agent_8, tick: 315}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_3, tick: 254}
  task_29: {agent: agent_6, tick: 198}
  task_30: {agent: agent_0, tick: 345}
  task_31: {agent: agent_7, tick: 292}
  task_32: {agent: agent_9, tick: 56}
  task_33: {agent: agent_5, tick: 348}
  task_34: {agent: agent_3, tick: 89}
  task_35: {agent: agent_5, tick: 132}
  task_36: {agent: agent_1, tick: 301}
  task_37: {agent: agent_6, tick: 348}
  task_38: {agent: agent_4, tick: 276}
  task_39: {agent: agent_0, tick: 179}
  task_40: {agent: agent_6, tick: 299}
  task_41: {agent: agent_3, tick: 320}
  task_42: {agent: agent_0, tick: 310}
  task_43: {agent: agent_8, tick: 240}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_7, tick: 171}
  task_46: {agent: agent_5, tick: 299}
  task_47: {agent: agent_6, tick: 109}
  task_48: {agent: agent_4, tick: 212}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.174359276
