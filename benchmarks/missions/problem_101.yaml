mission:
  name: problem_101
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [22.46, 786.08]
    capabilities: [sonar]
  - name: agent_1
    position: [793.35, 503.17]
    capabilities: [sonar, lidar]
  - name: agent_2
    position: [891.63, 453.26]
    capabilities: [camera, lidar]
  - name: agent_3
    position: [69.95, 193.01]
    capabilities: [lidar]
  - name: agent_4
    position: [111.85, 53.08]
    capabilities: [camera, sonar, lidar]
  - name: agent_5
    position: [753.22, 256.91]
    capabilities: [camera, gripper, sonar, lidar]
  - name: agent_6
    position: [77.69, 471.42]
    capabilities: [gripper, lidar]
  - name: agent_7
    position: [434.86, 157.62]
    capabilities: [gripper, sonar]
  - name: agent_8
    position: [751.55, 785.34]
    capabilities: [gripper, lidar]
  - name: agent_9
    position: [254.46, 21.15]
    capabilities: [camera]
tasks:
  - {name: task_0, position: [113.43, 478.68], capability: gripper, duration: 22.0}
  - {name: task_1, position: [796.18, 415.81], capability: camera, duration: 44.0}
  - {name: task_2, position: [108.22, 327.45], capability: sonar, duration: 59.0}
  - {name: task_3, position: [196.46, 734.03], capability: camera, duration: 40.0}
  - {name: task_4, position: [724.03, 366.54], capability: sonar, duration: 22.0}
  - {name: task_5, position: [750.04, 101.17], capability: camera, duration: 55.0}
  - {name: task_6, position: [44.55, 512.67], capability: lidar, duration: 18.0}
  - {name: task_7, position: [950.22, 847.94], capability: gripper, duration: 33.0}
  - {name: task_8, position: [583.27, 59.69], capability: camera, duration: 26.0}
  - {name: task_9, position: [581.79, 521.36], capability: sonar, duration: 55.0}
  - {name: task_10, position: [432.21, 239.96], capability: sonar, duration: 47.0}
  - {name: task_11, position: [558.1, 47.26], capability: gripper, duration: 37.0}
  - {name: task_12, position: [823.89, 232.79], capability: sonar, duration: 10.0}
  - {name: task_13, position: [369.42, 343.63], capability: camera, duration: 25.0}
  - {name: task_14, position: [661.34, 200.16], capability: camera, duration: 44.0}
  - {name: task_15, position: [362.25, 25.81], capability: gripper, duration: 9.0}
  - {name: task_16, position: [30.05, 17.99], capability: lidar, duration: 18.0}
  - {name: task_17, position: [481.55, 436.62], capability: gripper, duration: 38.0}
  - {name: task_18, position: [675.82, 54.84], capability: lidar, duration: 36.0}
  - {name: task_19, position: [283.03, 968.32], capability: sonar, duration: 14.0}
  - {name: task_20, position: [827.27, 52.29], capability: camera, duration: 17.0}
  - {name: task_21, position: [970.71, 378.71], capability: lidar, duration: 58.0}
  - {name: task_22, position: [951.14, 260.33], capability: camera, duration: 12.0}
  - {name: task_23, position: [533.07, 39.87], capability: gripper, duration: 44.0}
  - {name: task_24, position: [303.59, 25.93], capability: sonar, duration: 28.0}
  - {name: task_25, position: [28.96, 370.0], capability: lidar, duration: 43.0}
  - {name: task_26, position: [13.67, 152.89], capability: gripper, duration: 54.0}
  - {name: task_27, position: [400.28, 746.35], capability: camera, duration: 55.0}
  - {name: task_28, position: [861.56, 184.38], capability: gripper, duration: 9.0}
  - {name: task_29, position: [735.14, 294.35], capability: camera, duration: 24.0}
  - {name: task_30, position: [95.07, 881.79], capability: gripper, duration: 56.0}
  - {name: task_31, position: [956.0, 669.73], capability: camera, duration: 6.0}
  - {name: task_32, position: [154.27, 81.31], capability: gripper, duration: 22.0}
  - {name: task_33, position: [14.99, 357.45], capability: sonar, duration: 23.0}
  - {name: task_34, position: [343.24, 460.47], capability: sonar, duration: 16.0}
  - {name: task_35, position: [966.99, 406.79], capability: lidar, duration: 45.0}
  - {name: task_36, position: [437.59, 613.87], capability: camera, duration: 39.0}
  - {name: task_37, position: [537.36, 854.23], capability: sonar, duration: 8.0}
  - {name: task_38, position: [141.56, 955.62], capability: gripper, duration: 22.0}
  - {name: task_39, position: [460.47, 653.82], capability: camera, duration: 46.0}
  - {name: task_40, position: [762.06, 820.75], capability: camera, duration: 30.0}
  - {name: task_41, position: [705.17, 481.23], capability: lidar, duration: 38.0}
  - {name: task_42, position: [154.42, 880.35], capability: gripper, duration: 57.0}
  - {name: task_43, position: [734.67, 956.48], capability: sonar, duration: 40.0}
  - {name: task_44, position: [130.45, 740.79], capability: sonar, duration: 13.0}
  - {name: task_45, position: [920.39, 64.99], capability: camera, duration: 57.0}
  - {name: task_46, position: [759.2, 125.82], capability: lidar, duration: 14.0}
  - {name: task_47, position: [20.83, 990.56], capability: gripper, duration: 48.0}
  - {name: task_48, position: [120.75, 592.86], capability: camera, duration: 39.0}
  - {name: task_49, position: [127.18, 400.26], capability: sonar, duration: 17.0}
