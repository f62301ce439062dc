# Smallest mission for the node-level tests (clock barrier, locks).
mission: {name: two_agents, v_max: 10.0}
capabilities: [camera]
agents:
  - {name: agent_0, position: [0.0, 0.0], capabilities: [camera]}
  - {name: agent_1, position: [10.0, 0.0], capabilities: [camera]}
tasks:
  - {name: task_0, position: [5.0, 5.0], capability: camera, duration: 1.0}
  - {name: task_1, position: [8.0, 1.0], capability: camera, duration: 1.0}
