mission:
  name: problem_109
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [716.09, 802.31]
    capabilities: [sonar, lidar]
  - name: agent_1
    position: [65.27, 242.4]
    capabilities: [gripper, sonar]
  - name: agent_2
    position: [398.9, 553.92]
    capabilities: [camera, gripper, sonar]
  - name: agent_3
    position: [356.82, 697.34]
    capabilities: [gripper, sonar, lidar]
  - name: agent_4
    position: [281.67, 274.93]
    capabilities: [camera, sonar]
  - name: agent_5
    position: [91.0, 809.27]
    capabilities: [camera, sonar, lidar]
  - name: agent_6
    position: [948.3, 640.76]
    capabilities: [sonar]
  - name: agent_7
    position: [420.26, 196.32]
    capabilities: [camera, gripper]
  - name: agent_8
    position: [999.46, 355.12]
    capabilities: [camera, sonar, lidar]
  - name: agent_9
    position: [487.84, 435.18]
    capabilities: [camera, gripper, sonar]
tasks:
  - {name: task_0, position: [1.88, 739.96], capability: lidar, duration: 56.0}
  - {name: task_1, position: [808.81, 193.6], capability: camera, duration: 35.0}
  - {name: task_2, position: [369.73, 367.85], capability: gripper, duration: 48.0}
  - {name: task_3, position: [166.43, 294.7], capability: gripper, duration: 28.0}
  - {name: task_4, position: [649.66, 623.98], capability: sonar, duration: 26.0}
  - {name: task_5, position: [515.84, 673.5], capability: camera, duration: 41.0}
  - {name: task_6, position: [59.99, 452.42], capability: sonar, duration: 34.0}
  - {name: task_7, position: [188.65, 45.07], capability: sonar, duration: 52.0}
  - {name: task_8, position: [5.77, 295.39], capability: camera, duration: 23.0}
  - {name: task_9, position: [35.21, 173.71], capability: gripper, duration: 8.0}
  - {name: task_10, position: [506.26, 832.35], capability: sonar, duration: 57.0}
  - {name: task_11, position: [160.13, 456.52], capability: camera, duration: 54.0}
  - {name: task_12, position: [864.81, 530.51], capability: camera, duration: 8.0}
  - {name: task_13, position: [41.46, 943.89], capability: camera, duration: 14.0}
  - {name: task_14, position: [416.47, 757.9], capability: lidar, duration: 22.0}
  - {name: task_15, position: [557.26, 982.41], capability: gripper, duration: 47.0}
  - {name: task_16, position: [263.47, 677.57], capability: lidar, duration: 33.0}
  - {name: task_17, position: [361.66, 880.88], capability: lidar, duration: 29.0}
  - {name: task_18, position: [263.38, 786.34], capability: gripper, duration: 14.0}
  - {name: task_19, position: [93.22, 747.64], capability: sonar, duration: 47.0}
  - {name: task_20, position: [431.87, 568.75], capability: gripper, duration: 5.0}
  - {name: task_21, position: [552.98, 779.91], capability: sonar, duration: 43.0}
  - {name: task_22, position: [30.37, 953.84], capability: camera, duration: 44.0}
  - {name: task_23, position: [602.8, 755.79], capability: camera, duration: 37.0}
  - {name: task_24, position: [367.28, 467.4], capability: sonar, duration: 48.0}
  - {name: task_25, position: [649.4, 348.08], capability: camera, duration: 35.0}
  - {name: task_26, position: [980.94, 201.46], capability: gripper, duration: 45.0}
  - {name: task_27, position: [17.57, 915.96], capability: gripper, duration: 50.0}
  - {name: task_28, position: [151.87, 471.77], capability: gripper, duration: 58.0}
  - {name: task_29, position: [814.71, 741.89], capability: lidar, duration: 60.0}
  - {name: task_30, position: [389.38, 886.27], capability: lidar, duration: 27.0}
  - {name: task_31, position: [320.12, 742.01], capability: camera, duration: 23.0}
  - {name: task_32, position: [675.71, 338.37], capability: camera, duration: 19.0}
  - {name: task_33, position: [694.17, 993.72], capability: gripper, duration: 15.0}
  - {name: task_34, position: [272.15, 736.27], capability: sonar, duration: 36.0}
  - {name: task_35, position: [414.91, 892.76], capability: lidar, duration: 42.0}
  - {name: task_36, position: [999.29, 166.82], capability: gripper, duration: 27.0}
  - {name: task_37, position: [386.65, 768.72], capability: sonar, duration: 31.0}
  - {name: task_38, position: [342.82, 997.04], capability: camera, duration: 48.0}
  - {name: task_39, position: [518.27, 590.54], capability: camera, duration: 33.0}
  - {name: task_40, position: [974.73, 707.81], capability: sonar, duration: 48.0}
  - {name: task_41, position: [912.67, 183.5], capability: camera, duration: 60.0}
  - {name: task_42, position: [75.55, 229.7], capability: gripper, duration: 28.0}
  - {name: task_43, position: [879.73, 932.89], capability: gripper, duration: 24.0}
  - {name: task_44, position: [776.79, 199.49], capability: lidar, duration: 60.0}
  - {name: task_45, position: [250.17, 622.39], capability: gripper, duration: 44.0}
  - {name: task_46, position: [921.16, 352.69], capability: gripper, duration: 60.0}
  - {name: task_47, position: [673.99, 825.37], capability: lidar, duration: 10.0}
  - {name: task_48, position: [414.95, 485.77], capability: gripper, duration: 43.0}
  - {name: task_49, position: [21.52, 440.04], capability: sonar, duration: 20.0}
