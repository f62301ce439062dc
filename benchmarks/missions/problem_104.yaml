mission:
  name: problem_104
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [761.44, 664.84]
    capabilities: [sonar, lidar]
  - name: agent_1
    position: [439.9, 869.17]
    capabilities: [lidar]
  - name: agent_2
    position: [619.9, 3.8]
    capabilities: [gripper]
  - name: agent_3
    position: [999.5, 172.2]
    capabilities: [gripper]
  - name: agent_4
    position: [126.89, 219.49]
    capabilities: [camera, sonar]
  - name: agent_5
    position: [156.63, 647.08]
    capabilities: [gripper, sonar, lidar]
  - name: agent_6
    position: [227.24, 948.68]
    capabilities: [camera, gripper, sonar]
  - name: agent_7
    position: [599.39, 185.33]
    capabilities: [camera, lidar]
  - name: agent_8
    position: [966.53, 106.59]
    capabilities: [sonar]
  - name: agent_9
    position: [493.09, 709.88]
    capabilities: [camera]
tasks:
  - {name: task_0, position: [281.51, 574.49], capability: lidar, duration: 52.0}
  - {name: task_1, position: [663.94, 415.95], capability: lidar, duration: 20.0}
  - {name: task_2, position: [881.54, 462.31], capability: camera, duration: 32.0}
  - {name: task_3, position: [788.16, 711.39], capability: gripper, duration: 39.0}
  - {name: task_4, position: [699.63, 553.94], capability: sonar, duration: 19.0}
  - {name: task_5, position: [345.35, 256.71], capability: lidar, duration: 33.0}
  - {name: task_6, position: [979.2, 496.14], capability: lidar, duration: 7.0}
  - {name: task_7, position: [659.1, 191.58], capability: gripper, duration: 26.0}
  - {name: task_8, position: [691.77, 481.33], capability: lidar, duration: 53.0}
  - {name: task_9, position: [475.26, 9.28], capability: gripper, duration: 10.0}
  - {name: task_10, position: [902.54, 310.1], capability: lidar, duration: 57.0}
  - {name: task_11, position: [73.16, 294.19], capability: sonar, duration: 29.0}
  - {name: task_12, position: [88.59, 243.78], capability: sonar, duration: 6.0}
  - {name: task_13, position: [923.66, 781.34], capability: lidar, duration: 38.0}
  - {name: task_14, position: [794.84, 761.86], capability: lidar, duration: 56.0}
  - {name: task_15, position: [865.81, 992.18], capability: gripper, duration: 21.0}
  - {name: task_16, position: [995.27, 886.01], capability: gripper, duration: 13.0}
  - {name: task_17, position: [981.92, 107.16], capability: gripper, duration: 44.0}
  - {name: task_18, position: [287.6, 253.0], capability: sonar, duration: 34.0}
  - {name: task_19, position: [266.26, 335.34], capability: camera, duration: 21.0}
  - {name: task_20, position: [190.96, 927.78], capability: lidar, duration: 34.0}
  - {name: task_21, position: [720.93, 222.83], capability: gripper, duration: 20.0}
  - {name: task_22, position: [73.16, 197.95], capability: sonar, duration: 11.0}
  - {name: task_23, position: [412.41, 495.52], capability: lidar, duration: 53.0}
  - {name: task_24, position: [597.15, 31.08], capability: sonar, duration: 20.0}
  - {name: task_25, position: [518.03, 560.28], capability: gripper, duration: 21.0}
  - {name: task_26, position: [249.98, 810.36], capability: sonar, duration: 17.0}
  - {name: task_27, position: [768.09, 235.19], capability: lidar, duration: 9.0}
  - {name: task_28, position: [714.9, 967.58], capability: sonar, duration: 31.0}
  - {name: task_29, position: [925.75, 162.88], capability: sonar, duration: 23.0}
  - {name: task_30, position: [914.89, 508.96], capability: camera, duration: 41.0}
  - {name: task_31, position: [479.27, 506.3], capability: gripper, duration: 22.0}
  - {name: task_32, position: [339.43, 18.17], capability: lidar, duration: 15.0}
  - {name: task_33, position: [916.73, 854.19], capability: sonar, duration: 33.0}
  - {name: task_34, position: [553.33, 459.91], capability: gripper, duration: 54.0}
  - {name: task_35, position: [28.8, 822.91], capability: sonar, duration: 32.0}
  - {name: task_36, position: [671.21, 335.59], capability: gripper, duration: 45.0}
  - {name: task_37, position: [670.33, 222.15], capability: lidar, duration: 36.0}
  - {name: task_38, position: [107.75, 308.44], capability: camera, duration: 7.0}
  - {name: task_39, position: [624.66, 614.2], capability: gripper, duration: 20.0}
  - {name: task_40, position: [268.27, 402.46], capability: camera, duration: 37.0}
  - {name: task_41, position: [634.55, 608.76], capability: camera, duration: 50.0}
  - {name: task_42, position: [168.26, 391.37], capability: gripper, duration: 19.0}
  - {name: task_43, position: [605.27, 908.64], capability: camera, duration: 29.0}
  - {name: task_44, position: [548.19, 344.96], capability: gripper, duration: 11.0}
  - {name: task_45, position: [102.87, 942.49], capability: camera, duration: 48.0}
  - {name: task_46, position: [616.4, 93.06], capability: gripper, duration: 54.0}
  - {name: task_47, position: [347.6, 808.93], capability: sonar, duration: 55.0}
  - {name: task_48, position: [875.73, 19.86], capability: camera, duration: 23.0}
  - {name: task_49, position: [293.38, 912.62], capability: gripper, duration: 44.0}
