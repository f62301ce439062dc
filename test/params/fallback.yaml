# Overlay for test/planner_fallback.test: the only sonar agents are unwilling helpers (w_i = -0.5),
# so a failed sonar agent's tasks find no positive reply and the planner must be called.
agent:
  willingness_by_agent: {agent_0: -0.5, agent_1: -0.5}
