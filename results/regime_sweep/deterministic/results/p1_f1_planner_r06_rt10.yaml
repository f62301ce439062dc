mission: problem_1
approach: planner
seed: 111006
makespan_ticks: 367
tick_s: 1.0
failures:
  - {agent: agent_1, tick: 101, repaired_by: planner, cause: injected, kind: full}
replans: {planner: 1, agents: 0}
tasks: {total: 50, completed: 50, executions: 50}
completions:
  task_0: {agent: agent_4, tick: 282}
  task_1: {agent: agent_4, tick: 231}
  task_2: {agent: agent_6, tick: 362}
  task_3: {agent: agent_4, tick: 193}
  task_4: {agent: agent_1, tick: 91}
  task_5: {agent: agent_0, tick: 140}
  task_6: {agent: agent_2, tick: 43}
  task_7: {agent: agent_2, tick: 94}
  task_8: {agent: agent_5, tick: 359}
  task_9: {agent: agent_7, tick: 176}
  task_10: {agent: agent_3, tick: 359}
  task_11: {agent: agent_8, tick: 46}
  task_12: {agent: agent_5, tick: 253}
  task_13: {agent: agent_3, tick: 231}
  task_14: {agent: agent_8, tick: 172}
  task_15: {agent: agent_8, tick: 366}
  task_16: {agent: agent_8, tick: 211}
  task_17: {agent: agent_9, tick: 276}
  task_18: {agent: agent_6, tick: 196}
  task_19: {agent: agent_7, tick: 359}
  task_20: {agent: agent_9, tick: 100}
  task_21: {agent: agent_2, tick: 281}
  task_22: {agent: agent_3, tick: 293}
  task_23: {agent: agent_6, tick: 80}
  task_24: {agent: agent_5, tick: 203}
  task_25: {agent: agent_3, tick: 327}
  task_26: {agent: agent_2, tick: 365}
  task_27: {agent: agent_3, tick: 52}
  task_28: {agent: agent_1, tick: 69}
  task_29: {agent: agent_4, tick: 353}
  task_30: {agent: agent_6, tick: 346}
  task_31: {agent: agent_8, tick: 268}
  task_32: {agent: agent_9, tick: 194}
  task_33: {agent: agent_6, tick: 289}
  task_34: {agent: agent_3, tick: 157}
  task_35: {agent: agent_5, tick: 165}
  task_36: {agent: agent_4, tick: 50}
  task_37: {agent: agent_2, tick: 173}
  task_38: {agent: agent_0, tick: 278}
  task_39: {agent: agent_0, tick: 341}
  task_40: {agent: agent_9, tick: 331}
  task_41: {agent: agent_3, tick: 97}
  task_42: {agent: agent_0, tick: 54}
  task_43: {agent: agent_7, tick: 77}
  task_44: {agent: agent_7, tick: 143}
  task_45: {agent: agent_5, tick: 301}
  task_46: {agent: agent_7, tick: 237}
  task_47: {agent: agent_6, tick: 243}
  task_48: {agent: agent_0, tick: 214}
  task_49: {agent: agent_8, tick: 23}
wall_time_s: 0.182388686
