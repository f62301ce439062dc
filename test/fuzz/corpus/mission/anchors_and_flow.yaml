# Flow style, anchors and every optional spelling the loader accepts.
mission: {name: flow, v_max: 2.5}
capabilities: [camera, arm, "gripper"]
agents:
  - &base {name: a0, position: [0, 0], capabilities: [camera, arm]}
  - {name: a1, position: [-3.5, 4e1], capabilities: [gripper]}
tasks:
  - {name: t0, position: [1.0, 2.0], capability: camera, duration: 0}
  - {name: t1, position: [1e2, -2.0], capability: gripper, duration: 12.5}
  - name: t2
    position:
      - 7
      - 8
    capability: arm
    duration: 3
