# problem_1 with the ECTSP extensions (docs/design.md §14): 9 precedence chains (each doable by at
# least three agents), two destination depots, agents 1, 4, 7 at 8 m/s, objective max + 0.1 sum.
mission:
  name: precedence_1
  v_max: 10.0
  return_to_start: false
  objective:
    makespan: 1.0
    sum: 0.1
capabilities: [camera, gripper, sonar, lidar]
agents:
  - {name: agent_0, position: [702.92, 520.44], capabilities: [gripper, lidar]}
  - {name: agent_1, position: [71.05, 381.18], capabilities: [lidar], speed: 8.0}
  - {name: agent_2, position: [669.1, 599.93], capabilities: [gripper, sonar, lidar]}
  - {name: agent_3, position: [63.77, 463.23], capabilities: [camera, sonar, lidar]}
  - {name: agent_4, position: [211.94, 387.49], capabilities: [lidar], speed: 8.0}
  - {name: agent_5, position: [881.25, 427.96], capabilities: [camera, sonar, lidar]}
  - {name: agent_6, position: [837.47, 384.06], capabilities: [camera, gripper, sonar, lidar]}
  - {name: agent_7, position: [635.5, 308.98], capabilities: [camera], speed: 8.0}
  - {name: agent_8, position: [419.46, 214.75], capabilities: [camera]}
  - {name: agent_9, position: [685.4, 202.7], capabilities: [gripper]}
tasks:
  - {name: task_0, position: [963.44, 578.96], capability: lidar, duration: 36.0}
  - {name: task_1, position: [833.5, 515.94], capability: lidar, duration: 14.0}
  - {name: task_2, position: [627.0, 414.82], capability: gripper, duration: 10.0}
  - {name: task_3, position: [819.0, 275.44], capability: lidar, duration: 60.0, before: [task_14]}
  - {name: task_4, position: [539.26, 398.24], capability: lidar, duration: 6.0}
  - {name: task_5, position: [992.65, 419.58], capability: lidar, duration: 22.0}
  - {name: task_6, position: [497.44, 703.47], capability: sonar, duration: 23.0}
  - {name: task_7, position: [496.05, 705.49], capability: lidar, duration: 51.0, before: [task_33]}
  - {name: task_8, position: [816.64, 589.75], capability: sonar, duration: 44.0}
  - {name: task_9, position: [562.45, 169.68], capability: camera, duration: 21.0}
  - {name: task_10, position: [264.34, 999.09], capability: sonar, duration: 12.0}
  - {name: task_11, position: [269.24, 236.17], capability: camera, duration: 10.0}
  - {name: task_12, position: [768.13, 718.21], capability: sonar, duration: 35.0, before: [task_13]}
  - {name: task_13, position: [292.61, 787.57], capability: lidar, duration: 31.0}
  - {name: task_14, position: [217.95, 852.96], capability: camera, duration: 21.0}
  - {name: task_15, position: [540.05, 377.31], capability: camera, duration: 60.0}
  - {name: task_16, position: [72.9, 592.46], capability: camera, duration: 9.0}
  - {name: task_17, position: [196.06, 147.87], capability: gripper, duration: 35.0, before: [task_37]}
  - {name: task_18, position: [747.23, 127.69], capability: camera, duration: 28.0}
  - {name: task_19, position: [734.04, 899.87], capability: camera, duration: 51.0}
  - {name: task_20, position: [865.45, 594.98], capability: gripper, duration: 57.0, before: [task_30]}
  - {name: task_21, position: [911.68, 234.09], capability: sonar, duration: 43.0}
  - {name: task_22, position: [286.4, 904.35], capability: sonar, duration: 50.0}
  - {name: task_23, position: [211.19, 121.21], capability: lidar, duration: 13.0}
  - {name: task_24, position: [618.11, 733.16], capability: camera, duration: 37.0, before: [task_48]}
  - {name: task_25, position: [82.69, 924.62], capability: camera, duration: 14.0}
  - {name: task_26, position: [768.36, 480.24], capability: lidar, duration: 56.0}
  - {name: task_27, position: [125.62, 350.36], capability: sonar, duration: 40.0}
  - {name: task_28, position: [394.75, 311.4], capability: lidar, duration: 36.0, before: [task_7]}
  - {name: task_29, position: [734.78, 79.16], capability: lidar, duration: 16.0}
  - {name: task_30, position: [639.2, 471.62], capability: gripper, duration: 10.0}
  - {name: task_31, position: [185.06, 266.64], capability: camera, duration: 23.0}
  - {name: task_32, position: [652.14, 282.33], capability: gripper, duration: 48.0, before: [task_40]}
  - {name: task_33, position: [900.01, 81.04], capability: sonar, duration: 31.0}
  - {name: task_34, position: [17.18, 455.7], capability: sonar, duration: 22.0}
  - {name: task_35, position: [607.33, 737.59], capability: sonar, duration: 18.0}
  - {name: task_36, position: [249.19, 622.47], capability: lidar, duration: 27.0, before: [task_15]}
  - {name: task_37, position: [374.56, 594.93], capability: lidar, duration: 38.0}
  - {name: task_38, position: [982.82, 496.03], capability: lidar, duration: 48.0}
  - {name: task_39, position: [956.46, 821.28], capability: gripper, duration: 30.0}
  - {name: task_40, position: [262.93, 627.16], capability: gripper, duration: 6.0, before: [task_38]}
  - {name: task_41, position: [100.79, 272.48], capability: sonar, duration: 36.0}
  - {name: task_42, position: [887.55, 445.15], capability: gripper, duration: 35.0}
  - {name: task_43, position: [564.25, 554.13], capability: camera, duration: 52.0}
  - {name: task_44, position: [597.34, 283.49], capability: camera, duration: 22.0, before: [task_45]}
  - {name: task_45, position: [921.56, 689.99], capability: camera, duration: 32.0, before: [task_26]}
  - {name: task_46, position: [989.07, 232.55], capability: camera, duration: 17.0}
  - {name: task_47, position: [972.5, 207.44], capability: gripper, duration: 23.0}
  - {name: task_48, position: [826.14, 456.5], capability: lidar, duration: 57.0}
  - {name: task_49, position: [393.34, 224.58], capability: camera, duration: 21.0}
depots: [[500.0, 100.0], [150.0, 700.0]]
