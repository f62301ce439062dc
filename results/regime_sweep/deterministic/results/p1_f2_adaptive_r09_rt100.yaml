mission: problem_1
approach: adaptive
seed: 112009
makespan_ticks: 454
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 170, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_6, tick: 214, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_0, tick: 152}
  task_1: {agent: agent_4, tick: 220}
  task_2: {agent: agent_9, tick: 32}
  task_3: {agent: agent_4, tick: 121}
  task_4: {agent: agent_1, tick: 242}
  task_5: {agent: agent_0, tick: 52}
  task_6: {agent: agent_2, tick: 190}
  task_7: {agent: agent_2, tick: 71}
  task_8: {agent: agent_2, tick: 268}
  task_9: {agent: agent_7, tick: 241}
  task_10: {agent: agent_5, tick: 296}
  task_11: {agent: agent_3, tick: 165}
  task_12: {agent: agent_2, tick: 317}
  task_13: {agent: agent_1, tick: 77}
  task_14: {agent: agent_5, tick: 215}
  task_15: {agent: agent_7, tick: 175}
  task_16: {agent: agent_5, tick: 132}
  task_17: {agent: agent_9, tick: 277}
  task_18: {agent: agent_6, tick: 175}
  task_19: {agent: agent_8, tick: 205}
  task_20: {agent: agent_0, tick: 288}
  task_21: {agent: agent_2, tick: 453}
  task_22: {agent: agent_5, tick: 274}
  task_23: {agent: agent_1, tick: 157}
  task_24: {agent: agent_7, tick: 79}
  task_25: {agent: agent_5, tick: 179}
  task_26: {agent: agent_4, tick: 198}
  task_27: {agent: agent_3, tick: 137}
  task_28: {agent: agent_1, tick: 219}
  task_29: {agent: agent_6, tick: 142}
  task_30: {agent: agent_9, tick: 128}
  task_31: {agent: agent_3, tick: 86}
  task_32: {agent: agent_9, tick: 195}
  task_33: {agent: agent_6, tick: 61}
  task_34: {agent: agent_5, tick: 108}
  task_35: {agent: agent_2, tick: 351}
  task_36: {agent: agent_1, tick: 306}
  task_37: {agent: agent_2, tick: 125}
  task_38: {agent: agent_0, tick: 108}
  task_39: {agent: agent_0, tick: 207}
  task_40: {agent: agent_2, tick: 143}
  task_41: {agent: agent_3, tick: 55}
  task_42: {agent: agent_9, tick: 93}
  task_43: {agent: agent_8, tick: 295}
  task_44: {agent: agent_7, tick: 208}
  task_45: {agent: agent_8, tick: 126}
  task_46: {agent: agent_6, tick: 96}
  task_47: {agent: agent_0, tick: 351}
  task_48: {agent: agent_4, tick: 283}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.10245662
