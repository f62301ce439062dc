mission:
  name: problem_108
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [367.88, 782.34]
    capabilities: [camera]
  - name: agent_1
    position: [667.38, 305.11]
    capabilities: [gripper, sonar, lidar]
  - name: agent_2
    position: [808.63, 993.18]
    capabilities: [camera, gripper, lidar]
  - name: agent_3
    position: [839.22, 219.87]
    capabilities: [camera, sonar, lidar]
  - name: agent_4
    position: [750.99, 438.57]
    capabilities: [gripper, sonar]
  - name: agent_5
    position: [966.31, 627.39]
    capabilities: [sonar]
  - name: agent_6
    position: [900.68, 993.32]
    capabilities: [gripper, sonar]
  - name: agent_7
    position: [732.7, 109.27]
    capabilities: [camera]
  - name: agent_8
    position: [497.39, 606.47]
    capabilities: [sonar, lidar]
  - name: agent_9
    position: [769.5, 429.18]
    capabilities: [sonar]
tasks:
  - {name: task_0, position: [253.53, 947.09], capability: lidar, duration: 40.0}
  - {name: task_1, position: [334.32, 654.96], capability: gripper, duration: 30.0}
  - {name: task_2, position: [32.01, 323.27], capability: camera, duration: 33.0}
  - {name: task_3, position: [288.47, 588.7], capability: gripper, duration: 31.0}
  - {name: task_4, position: [336.85, 276.2], capability: sonar, duration: 33.0}
  - {name: task_5, position: [10.43, 81.13], capability: sonar, duration: 19.0}
  - {name: task_6, position: [538.61, 728.69], capability: gripper, duration: 46.0}
  - {name: task_7, position: [370.22, 450.67], capability: sonar, duration: 39.0}
  - {name: task_8, position: [859.14, 197.16], capability: gripper, duration: 51.0}
  - {name: task_9, position: [29.76, 591.77], capability: camera, duration: 57.0}
  - {name: task_10, position: [137.83, 478.73], capability: gripper, duration: 54.0}
  - {name: task_11, position: [821.73, 392.47], capability: camera, duration: 10.0}
  - {name: task_12, position: [15.58, 128.8], capability: gripper, duration: 49.0}
  - {name: task_13, position: [648.19, 208.61], capability: sonar, duration: 28.0}
  - {name: task_14, position: [124.73, 593.24], capability: camera, duration: 34.0}
  - {name: task_15, position: [470.48, 388.11], capability: camera, duration: 32.0}
  - {name: task_16, position: [939.53, 950.66], capability: camera, duration: 41.0}
  - {name: task_17, position: [827.01, 412.49], capability: camera, duration: 58.0}
  - {name: task_18, position: [485.57, 607.14], capability: sonar, duration: 12.0}
  - {name: task_19, position: [735.98, 199.06], capability: sonar, duration: 41.0}
  - {name: task_20, position: [753.5, 602.19], capability: camera, duration: 17.0}
  - {name: task_21, position: [787.99, 851.87], capability: camera, duration: 21.0}
  - {name: task_22, position: [144.37, 288.04], capability: gripper, duration: 22.0}
  - {name: task_23, position: [591.51, 541.65], capability: sonar, duration: 33.0}
  - {name: task_24, position: [350.2, 529.73], capability: camera, duration: 17.0}
  - {name: task_25, position: [503.74, 179.8], capability: lidar, duration: 47.0}
  - {name: task_26, position: [835.85, 224.0], capability: lidar, duration: 39.0}
  - {name: task_27, position: [636.33, 842.74], capability: lidar, duration: 19.0}
  - {name: task_28, position: [762.92, 579.45], capability: lidar, duration: 54.0}
  - {name: task_29, position: [862.69, 599.6], capability: camera, duration: 18.0}
  - {name: task_30, position: [823.64, 840.37], capability: gripper, duration: 31.0}
  - {name: task_31, position: [235.47, 554.97], capability: lidar, duration: 16.0}
  - {name: task_32, position: [595.04, 356.03], capability: gripper, duration: 39.0}
  - {name: task_33, position: [943.08, 80.54], capability: sonar, duration: 12.0}
  - {name: task_34, position: [795.72, 802.16], capability: lidar, duration: 20.0}
  - {name: task_35, position: [756.26, 959.01], capability: lidar, duration: 38.0}
  - {name: task_36, position: [914.13, 504.06], capability: lidar, duration: 42.0}
  - {name: task_37, position: [5.17, 969.14], capability: lidar, duration: 28.0}
  - {name: task_38, position: [198.27, 687.01], capability: camera, duration: 48.0}
  - {name: task_39, position: [326.06, 230.43], capability: camera, duration: 51.0}
  - {name: task_40, position: [478.18, 625.14], capability: camera, duration: 58.0}
  - {name: task_41, position: [422.62, 234.07], capability: sonar, duration: 43.0}
  - {name: task_42, position: [424.04, 17.83], capability: gripper, duration: 7.0}
  - {name: task_43, position: [179.4, 35.55], capability: lidar, duration: 16.0}
  - {name: task_44, position: [114.88, 69.98], capability: lidar, duration: 54.0}
  - {name: task_45, position: [766.28, 854.78], capability: sonar, duration: 27.0}
  - {name: task_46, position: [464.99, 934.04], capability: gripper, duration: 45.0}
  - {name: task_47, position: [316.62, 929.98], capability: sonar, duration: 49.0}
  - {name: task_48, position: [677.92, 19.56], capability: sonar, duration: 28.0}
  - {name: task_49, position: [133.9, 448.34], capability: lidar, duration: 58.0}
