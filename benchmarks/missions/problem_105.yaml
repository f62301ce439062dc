mission:
  name: problem_105
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [451.87, 897.49]
    capabilities: [lidar]
  - name: agent_1
    position: [978.7, 66.39]
    capabilities: [camera]
  - name: agent_2
    position: [509.0, 58.81]
    capabilities: [sonar]
  - name: agent_3
    position: [983.41, 183.03]
    capabilities: [camera, sonar]
  - name: agent_4
    position: [123.65, 939.24]
    capabilities: [camera, gripper, sonar, lidar]
  - name: agent_5
    position: [42.05, 264.92]
    capabilities: [camera, gripper, sonar, lidar]
  - name: agent_6
    position: [755.4, 380.75]
    capabilities: [gripper, lidar]
  - name: agent_7
    position: [11.91, 604.58]
    capabilities: [camera, gripper, sonar, lidar]
  - name: agent_8
    position: [897.43, 467.96]
    capabilities: [gripper, sonar]
  - name: agent_9
    position: [599.82, 623.05]
    capabilities: [camera, gripper, sonar]
tasks:
  - {name: task_0, position: [306.11, 8.05], capability: gripper, duration: 7.0}
  - {name: task_1, position: [872.45, 254.83], capability: camera, duration: 47.0}
  - {name: task_2, position: [859.37, 586.26], capability: lidar, duration: 20.0}
  - {name: task_3, position: [439.45, 568.21], capability: gripper, duration: 51.0}
  - {name: task_4, position: [243.35, 615.67], capability: gripper, duration: 57.0}
  - {name: task_5, position: [461.74, 192.95], capability: lidar, duration: 20.0}
  - {name: task_6, position: [966.56, 363.52], capability: sonar, duration: 10.0}
  - {name: task_7, position: [632.66, 153.4], capability: camera, duration: 9.0}
  - {name: task_8, position: [353.31, 296.61], capability: lidar, duration: 54.0}
  - {name: task_9, position: [719.74, 345.2], capability: sonar, duration: 8.0}
  - {name: task_10, position: [660.05, 570.18], capability: sonar, duration: 40.0}
  - {name: task_11, position: [997.76, 963.49], capability: gripper, duration: 22.0}
  - {name: task_12, position: [345.5, 307.87], capability: gripper, duration: 26.0}
  - {name: task_13, position: [532.83, 535.46], capability: camera, duration: 48.0}
  - {name: task_14, position: [925.42, 582.21], capability: camera, duration: 25.0}
  - {name: task_15, position: [657.82, 737.25], capability: sonar, duration: 57.0}
  - {name: task_16, position: [75.32, 678.34], capability: camera, duration: 25.0}
  - {name: task_17, position: [321.39, 490.55], capability: sonar, duration: 20.0}
  - {name: task_18, position: [486.15, 976.59], capability: camera, duration: 12.0}
  - {name: task_19, position: [987.83, 365.46], capability: sonar, duration: 15.0}
  - {name: task_20, position: [421.88, 389.83], capability: gripper, duration: 13.0}
  - {name: task_21, position: [229.69, 921.62], capability: camera, duration: 60.0}
  - {name: task_22, position: [535.71, 655.35], capability: lidar, duration: 50.0}
  - {name: task_23, position: [441.87, 148.24], capability: camera, duration: 10.0}
  - {name: task_24, position: [45.38, 542.91], capability: gripper, duration: 35.0}
  - {name: task_25, position: [314.31, 473.41], capability: gripper, duration: 31.0}
  - {name: task_26, position: [849.56, 249.74], capability: gripper, duration: 56.0}
  - {name: task_27, position: [88.22, 117.09], capability: gripper, duration: 59.0}
  - {name: task_28, position: [58.79, 85.87], capability: camera, duration: 21.0}
  - {name: task_29, position: [438.67, 848.7], capability: lidar, duration: 48.0}
  - {name: task_30, position: [522.83, 343.27], capability: lidar, duration: 42.0}
  - {name: task_31, position: [473.33, 899.73], capability: camera, duration: 41.0}
  - {name: task_32, position: [748.9, 971.48], capability: gripper, duration: 50.0}
  - {name: task_33, position: [465.88, 894.27], capability: sonar, duration: 50.0}
  - {name: task_34, position: [922.67, 777.47], capability: camera, duration: 22.0}
  - {name: task_35, position: [325.9, 718.73], capability: lidar, duration: 51.0}
  - {name: task_36, position: [595.54, 464.49], capability: gripper, duration: 26.0}
  - {name: task_37, position: [702.84, 486.89], capability: gripper, duration: 19.0}
  - {name: task_38, position: [828.32, 979.83], capability: camera, duration: 9.0}
  - {name: task_39, position: [939.59, 259.39], capability: sonar, duration: 36.0}
  - {name: task_40, position: [874.74, 111.0], capability: sonar, duration: 51.0}
  - {name: task_41, position: [383.92, 72.17], capability: gripper, duration: 16.0}
  - {name: task_42, position: [288.01, 623.08], capability: lidar, duration: 36.0}
  - {name: task_43, position: [108.78, 506.86], capability: camera, duration: 52.0}
  - {name: task_44, position: [425.45, 845.1], capability: sonar, duration: 6.0}
  - {name: task_45, position: [560.85, 921.15], capability: camera, duration: 38.0}
  - {name: task_46, position: [737.44, 572.99], capability: sonar, duration: 55.0}
  - {name: task_47, position: [235.57, 508.16], capability: sonar, duration: 49.0}
  - {name: task_48, position: [777.96, 675.59], capability: camera, duration: 55.0}
  - {name: task_49, position: [491.16, 203.2], capability: lidar, duration: 11.0}
