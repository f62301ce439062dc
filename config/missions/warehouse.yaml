mission:
  name: warehouse
  v_max: 2.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [128.5, 43.5]
    capabilities: [sonar]
  - name: agent_1
    position: [147.5, 9.5]
    capabilities: [camera, gripper]
  - name: agent_2
    position: [52.5, 58.5]
    capabilities: [lidar]
  - name: agent_3
    position: [23.5, 5.5]
    capabilities: [camera, gripper, sonar, lidar]
  - name: agent_4
    position: [60.5, 31.5]
    capabilities: [gripper, sonar, lidar]
  - name: agent_5
    position: [152.5, 24.5]
    capabilities: [lidar]
  - name: agent_6
    position: [37.5, 55.5]
    capabilities: [camera, gripper, lidar]
  - name: agent_7
    position: [24.5, 16.5]
    capabilities: [gripper, sonar, lidar]
  - name: agent_8
    position: [108.5, 1.5]
    capabilities: [camera, sonar, lidar]
  - name: agent_9
    position: [109.5, 31.5]
    capabilities: [sonar, lidar]
tasks:
  - {name: task_0, position: [16.5, 40.5], capability: lidar, duration: 58.0}
  - {name: task_1, position: [135.5, 55.5], capability: camera, duration: 43.0}
  - {name: task_2, position: [48.5, 13.5], capability: sonar, duration: 49.0}
  - {name: task_3, position: [151.5, 38.5], capability: sonar, duration: 26.0}
  - {name: task_4, position: [10.5, 60.5], capability: sonar, duration: 55.0}
  - {name: task_5, position: [6.5, 35.5], capability: lidar, duration: 33.0}
  - {name: task_6, position: [102.5, 57.5], capability: camera, duration: 39.0}
  - {name: task_7, position: [149.5, 25.5], capability: gripper, duration: 10.0}
  - {name: task_8, position: [18.5, 51.5], capability: gripper, duration: 59.0}
  - {name: task_9, position: [158.5, 61.5], capability: sonar, duration: 27.0}
  - {name: task_10, position: [2.5, 52.5], capability: camera, duration: 60.0}
  - {name: task_11, position: [17.5, 26.5], capability: lidar, duration: 22.0}
  - {name: task_12, position: [65.5, 31.5], capability: sonar, duration: 33.0}
  - {name: task_13, position: [17.5, 20.5], capability: gripper, duration: 44.0}
  - {name: task_14, position: [4.5, 53.5], capability: lidar, duration: 50.0}
  - {name: task_15, position: [37.5, 37.5], capability: sonar, duration: 44.0}
  - {name: task_16, position: [159.5, 34.5], capability: camera, duration: 8.0}
  - {name: task_17, position: [46.5, 19.5], capability: gripper, duration: 60.0}
  - {name: task_18, position: [6.5, 38.5], capability: camera, duration: 20.0}
  - {name: task_19, position: [20.5, 15.5], capability: camera, duration: 10.0}
  - {name: task_20, position: [5.5, 48.5], capability: sonar, duration: 43.0}
  - {name: task_21, position: [29.5, 34.5], capability: gripper, duration: 48.0}
  - {name: task_22, position: [15.5, 49.5], capability: gripper, duration: 17.0}
  - {name: task_23, position: [153.5, 52.5], capability: camera, duration: 21.0}
  - {name: task_24, position: [31.5, 34.5], capability: gripper, duration: 13.0}
  - {name: task_25, position: [143.5, 61.5], capability: camera, duration: 38.0}
  - {name: task_26, position: [24.5, 5.5], capability: camera, duration: 16.0}
  - {name: task_27, position: [12.5, 10.5], capability: gripper, duration: 35.0}
  - {name: task_28, position: [104.5, 46.5], capability: camera, duration: 10.0}
  - {name: task_29, position: [120.5, 25.5], capability: sonar, duration: 54.0}
  - {name: task_30, position: [118.5, 1.5], capability: lidar, duration: 53.0}
  - {name: task_31, position: [67.5, 37.5], capability: gripper, duration: 57.0}
  - {name: task_32, position: [151.5, 56.5], capability: camera, duration: 33.0}
  - {name: task_33, position: [16.5, 43.5], capability: gripper, duration: 55.0}
  - {name: task_34, position: [80.5, 39.5], capability: lidar, duration: 17.0}
  - {name: task_35, position: [137.5, 7.5], capability: lidar, duration: 13.0}
  - {name: task_36, position: [140.5, 38.5], capability: sonar, duration: 10.0}
  - {name: task_37, position: [91.5, 36.5], capability: camera, duration: 56.0}
  - {name: task_38, position: [157.5, 13.5], capability: camera, duration: 47.0}
  - {name: task_39, position: [36.5, 30.5], capability: lidar, duration: 56.0}
  - {name: task_40, position: [3.5, 8.5], capability: gripper, duration: 37.0}
  - {name: task_41, position: [9.5, 40.5], capability: gripper, duration: 22.0}
  - {name: task_42, position: [58.5, 60.5], capability: sonar, duration: 45.0}
  - {name: task_43, position: [16.5, 5.5], capability: lidar, duration: 16.0}
  - {name: task_44, position: [42.5, 40.5], capability: gripper, duration: 24.0}
  - {name: task_45, position: [113.5, 6.5], capability: camera, duration: 20.0}
  - {name: task_46, position: [68.5, 4.5], capability: gripper, duration: 41.0}
  - {name: task_47, position: [6.5, 18.5], capability: gripper, duration: 48.0}
  - {name: task_48, position: [144.5, 55.5], capability: camera, duration: 33.0}
  - {name: task_49, position: [113.5, 30.5], capability: camera, duration: 30.0}
map:
  file: ../maps/warehouse-10-20-10-2-1.map
  format: movingai
  cell_size: 1.0
  origin: [0.0, 0.0]
  robot_radius: 0.0
