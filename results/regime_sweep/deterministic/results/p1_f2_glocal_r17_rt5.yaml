mission: problem_1
approach: glocal
seed: 112017
makespan_ticks: 463
tick_s: 1.0
failures:
  - {agent: agent_2, tick: 81, repaired_by: agents, cause: injected, kind: full}
  - {agent: agent_6, tick: 327, repaired_by: agents, cause: injected, kind: full}
replans: {planner: 0, agents: 2}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 296}
  task_1: {agent: agent_1, tick: 246}
  task_2: {agent: agent_6, tick: 31}
  task_3: {agent: agent_6, tick: 303}
  task_4: {agent: agent_3, tick: 212}
  task_5: {agent: agent_0, tick: 143}
  task_6: {agent: agent_5, tick: 216}
  task_7: {agent: agent_4, tick: 181}
  task_8: {agent: agent_5, tick: 61}
  task_9: {agent: agent_8, tick: 208}
  task_10: {agent: agent_5, tick: 352}
  task_11: {agent: agent_6, tick: 150}
  task_12: {agent: agent_5, tick: 128}
  task_13: {agent: agent_5, tick: 269}
  task_14: {agent: agent_7, tick: 147}
  task_15: {agent: agent_8, tick: 166}
  task_16: {agent: agent_7, tick: 96}
  task_17: {agent: agent_9, tick: 288}
  task_18: {agent: agent_8, tick: 255}
  task_19: {agent: agent_7, tick: 292}
  task_20: {agent: agent_9, tick: 120}
  task_21: {agent: agent_3, tick: 416}
  task_22: {agent: agent_5, tick: 331}
  task_23: {agent: agent_3, tick: 142}
  task_24: {agent: agent_5, tick: 180}
  task_25: {agent: agent_7, tick: 176}
  task_26: {agent: agent_0, tick: 63}
  task_27: {agent: agent_6, tick: 121}
  task_28: {agent: agent_6, tick: 200}
  task_29: {agent: agent_1, tick: 187}
  task_30: {agent: agent_9, tick: 37}
  task_31: {agent: agent_3, tick: 114}
  task_32: {agent: agent_9, tick: 205}
  task_33: {agent: agent_3, tick: 462}
  task_34: {agent: agent_3, tick: 26}
  task_35: {agent: agent_2, tick: 33}
  task_36: {agent: agent_4, tick: 104}
  task_37: {agent: agent_4, tick: 64}
  task_38: {agent: agent_4, tick: 282}
  task_39: {agent: agent_0, tick: 214}
  task_40: {agent: agent_0, tick: 292}
  task_41: {agent: agent_3, tick: 82}
  task_42: {agent: agent_0, tick: 111}
  task_43: {agent: agent_8, tick: 88}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_3, tick: 292}
  task_46: {agent: agent_8, tick: 298}
  task_47: {agent: agent_9, tick: 428}
  task_48: {agent: agent_1, tick: 132}
  task_49: {agent: agent_3, tick: 184}
wall_time_s: 0.133752844
