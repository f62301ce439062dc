# Planner-fallback scenario: only agent_0 and agent_1 have sonar, and both are unwilling to
# help (test/params/fallback.yaml), so when one fails no survivor takes its tasks locally.
mission: {name: fallback, v_max: 10.0, return_to_start: false}
capabilities: [camera, sonar]
agents:
- name: agent_0
  position: [118.0, 51.6]
  capabilities: [sonar]
- name: agent_1
  position: [198.0, 77.5]
  capabilities: [sonar]
- name: agent_2
  position: [33.3, 200.8]
  capabilities: [camera]
- name: agent_3
  position: [459.0, 400.2]
  capabilities: [camera]
- name: agent_4
  position: [382.6, 111.0]
  capabilities: [camera]
- name: agent_5
  position: [268.3, 138.3]
  capabilities: [camera]
- name: agent_6
  position: [86.3, 53.1]
  capabilities: [camera]
- name: agent_7
  position: [107.2, 463.7]
  capabilities: [camera]
- name: agent_8
  position: [414.5, 403.3]
  capabilities: [camera]
- name: agent_9
  position: [400.2, 96.7]
  capabilities: [camera]
tasks:
- name: task_0
  position: [154.9, 313.5]
  capability: sonar
  duration: 10.0
- name: task_1
  position: [365.9, 427.3]
  capability: sonar
  duration: 10.0
- name: task_2
  position: [440.0, 43.4]
  capability: sonar
  duration: 10.0
- name: task_3
  position: [302.9, 335.9]
  capability: sonar
  duration: 10.0
- name: task_4
  position: [253.0, 88.9]
  capability: sonar
  duration: 10.0
- name: task_5
  position: [236.8, 44.7]
  capability: sonar
  duration: 10.0
- name: task_6
  position: [467.3, 432.7]
  capability: sonar
  duration: 10.0
- name: task_7
  position: [273.8, 150.1]
  capability: sonar
  duration: 10.0
- name: task_8
  position: [454.4, 286.2]
  capability: sonar
  duration: 10.0
- name: task_9
  position: [441.2, 424.0]
  capability: sonar
  duration: 10.0
- name: task_10
  position: [254.2, 207.0]
  capability: sonar
  duration: 10.0
- name: task_11
  position: [299.5, 215.5]
  capability: sonar
  duration: 10.0
- name: task_12
  position: [80.7, 152.6]
  capability: sonar
  duration: 10.0
- name: task_13
  position: [406.3, 21.6]
  capability: sonar
  duration: 10.0
- name: task_14
  position: [23.2, 313.2]
  capability: sonar
  duration: 10.0
- name: task_15
  position: [140.2, 267.3]
  capability: sonar
  duration: 10.0
