mission:
  name: problem_102
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [667.34, 814.1]
    capabilities: [gripper, sonar, lidar]
  - name: agent_1
    position: [641.28, 469.69]
    capabilities: [camera]
  - name: agent_2
    position: [366.32, 691.93]
    capabilities: [gripper, lidar]
  - name: agent_3
    position: [956.94, 391.38]
    capabilities: [camera, sonar, lidar]
  - name: agent_4
    position: [370.53, 369.83]
    capabilities: [sonar]
  - name: agent_5
    position: [977.45, 995.43]
    capabilities: [camera, sonar]
  - name: agent_6
    position: [779.42, 377.29]
    capabilities: [camera, gripper, lidar]
  - name: agent_7
    position: [723.43, 640.41]
    capabilities: [camera, gripper, lidar]
  - name: agent_8
    position: [171.9, 724.38]
    capabilities: [sonar]
  - name: agent_9
    position: [607.18, 823.88]
    capabilities: [camera, gripper]
tasks:
  - {name: task_0, position: [81.72, 278.76], capability: lidar, duration: 30.0}
  - {name: task_1, position: [228.64, 556.86], capability: sonar, duration: 50.0}
  - {name: task_2, position: [851.01, 648.09], capability: sonar, duration: 39.0}
  - {name: task_3, position: [163.02, 169.55], capability: sonar, duration: 57.0}
  - {name: task_4, position: [357.12, 693.35], capability: camera, duration: 29.0}
  - {name: task_5, position: [105.77, 274.5], capability: camera, duration: 47.0}
  - {name: task_6, position: [174.12, 842.72], capability: lidar, duration: 33.0}
  - {name: task_7, position: [684.96, 982.7], capability: camera, duration: 51.0}
  - {name: task_8, position: [689.25, 929.34], capability: lidar, duration: 47.0}
  - {name: task_9, position: [528.58, 313.76], capability: sonar, duration: 22.0}
  - {name: task_10, position: [375.31, 146.95], capability: sonar, duration: 29.0}
  - {name: task_11, position: [184.87, 287.6], capability: sonar, duration: 25.0}
  - {name: task_12, position: [524.92, 612.71], capability: sonar, duration: 29.0}
  - {name: task_13, position: [377.33, 132.11], capability: gripper, duration: 31.0}
  - {name: task_14, position: [255.35, 131.56], capability: gripper, duration: 7.0}
  - {name: task_15, position: [341.93, 70.65], capability: lidar, duration: 31.0}
  - {name: task_16, position: [149.53, 751.51], capability: sonar, duration: 20.0}
  - {name: task_17, position: [895.81, 130.35], capability: camera, duration: 11.0}
  - {name: task_18, position: [558.19, 916.73], capability: gripper, duration: 29.0}
  - {name: task_19, position: [445.45, 958.33], capability: lidar, duration: 12.0}
  - {name: task_20, position: [78.92, 0.35], capability: camera, duration: 54.0}
  - {name: task_21, position: [369.5, 729.77], capability: lidar, duration: 45.0}
  - {name: task_22, position: [474.88, 564.42], capability: lidar, duration: 39.0}
  - {name: task_23, position: [298.73, 193.83], capability: sonar, duration: 46.0}
  - {name: task_24, position: [8.54, 332.8], capability: sonar, duration: 42.0}
  - {name: task_25, position: [226.55, 936.1], capability: gripper, duration: 25.0}
  - {name: task_26, position: [149.85, 749.59], capability: sonar, duration: 29.0}
  - {name: task_27, position: [628.58, 745.14], capability: gripper, duration: 53.0}
  - {name: task_28, position: [795.45, 466.42], capability: gripper, duration: 45.0}
  - {name: task_29, position: [481.38, 661.61], capability: lidar, duration: 13.0}
  - {name: task_30, position: [47.6, 680.98], capability: gripper, duration: 51.0}
  - {name: task_31, position: [375.88, 210.17], capability: gripper, duration: 25.0}
  - {name: task_32, position: [16.12, 828.38], capability: camera, duration: 6.0}
  - {name: task_33, position: [95.59, 473.77], capability: camera, duration: 56.0}
  - {name: task_34, position: [662.36, 665.64], capability: gripper, duration: 37.0}
  - {name: task_35, position: [73.3, 69.39], capability: lidar, duration: 35.0}
  - {name: task_36, position: [472.37, 259.07], capability: lidar, duration: 19.0}
  - {name: task_37, position: [218.38, 965.23], capability: lidar, duration: 52.0}
  - {name: task_38, position: [136.37, 934.77], capability: camera, duration: 12.0}
  - {name: task_39, position: [954.16, 311.56], capability: lidar, duration: 21.0}
  - {name: task_40, position: [733.02, 594.22], capability: camera, duration: 34.0}
  - {name: task_41, position: [915.82, 46.37], capability: gripper, duration: 16.0}
  - {name: task_42, position: [367.28, 716.95], capability: camera, duration: 16.0}
  - {name: task_43, position: [861.98, 645.13], capability: camera, duration: 28.0}
  - {name: task_44, position: [580.44, 610.52], capability: gripper, duration: 19.0}
  - {name: task_45, position: [471.45, 22.2], capability: lidar, duration: 17.0}
  - {name: task_46, position: [796.6, 554.76], capability: lidar, duration: 7.0}
  - {name: task_47, position: [610.16, 891.56], capability: lidar, duration: 41.0}
  - {name: task_48, position: [307.75, 621.49], capability: lidar, duration: 19.0}
  - {name: task_49, position: [537.28, 805.81], capability: sonar, duration: 27.0}
