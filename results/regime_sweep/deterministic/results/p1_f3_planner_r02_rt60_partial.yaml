mission: problem_1
approach: planner
seed: 113002
makespan_ticks: 680
tick_s: 1.0
failures:
  - {agent: agent_3, tick: 93, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
  - {agent: agent_0, tick: 245, repaired_by: planner, cause: injected, kind: partial, capability: lidar}
  - {agent: agent_2, tick: 409, repaired_by: planner, cause: injected, kind: partial, capability: sonar}
replans: {planner: 3, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_1, tick: 667}
  task_1: {agent: agent_0, tick: 27}
  task_2: {agent: agent_9, tick: 176}
  task_3: {agent: agent_1, tick: 375}
  task_4: {agent: agent_4, tick: 38}
  task_5: {agent: agent_5, tick: 635}
  task_6: {agent: agent_5, tick: 93}
  task_7: {agent: agent_1, tick: 203}
  task_8: {agent: agent_2, tick: 348}
  task_9: {agent: agent_8, tick: 216}
  task_10: {agent: agent_6, tick: 490}
  task_11: {agent: agent_3, tick: 40}
  task_12: {agent: agent_2, tick: 50}
  task_13: {agent: agent_3, tick: 375}
  task_14: {agent: agent_7, tick: 647}
  task_15: {agent: agent_7, tick: 409}
  task_16: {agent: agent_6, tick: 375}
  task_17: {agent: agent_9, tick: 378}
  task_18: {agent: agent_8, tick: 61}
  task_19: {agent: agent_7, tick: 574}
  task_20: {agent: agent_0, tick: 370}
  task_21: {agent: agent_5, tick: 531}
  task_22: {agent: agent_6, tick: 550}
  task_23: {agent: agent_5, tick: 229}
  task_24: {agent: agent_8, tick: 378}
  task_25: {agent: agent_3, tick: 533}
  task_26: {agent: agent_1, tick: 609}
  task_27: {agent: agent_6, tick: 679}
  task_28: {agent: agent_1, tick: 512}
  task_29: {agent: agent_2, tick: 551}
  task_30: {agent: agent_2, tick: 193}
  task_31: {agent: agent_8, tick: 637}
  task_32: {agent: agent_9, tick: 237}
  task_33: {agent: agent_5, tick: 577}
  task_34: {agent: agent_6, tick: 624}
  task_35: {agent: agent_5, tick: 59}
  task_36: {agent: agent_4, tick: 549}
  task_37: {agent: agent_4, tick: 232}
  task_38: {agent: agent_0, tick: 212}
  task_39: {agent: agent_6, tick: 210}
  task_40: {agent: agent_9, tick: 523}
  task_41: {agent: agent_5, tick: 349}
  task_42: {agent: agent_6, tick: 42}
  task_43: {agent: agent_7, tick: 204}
  task_44: {agent: agent_7, tick: 26}
  task_45: {agent: agent_8, tick: 529}
  task_46: {agent: agent_3, tick: 192}
  task_47: {agent: agent_9, tick: 51}
  task_48: {agent: agent_0, tick: 90}
  task_49: {agent: agent_8, tick: 177}
wall_time_s: 0.328734569
