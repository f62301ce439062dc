mission:
  name: problem_106
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [592.1, 361.42]
    capabilities: [sonar, lidar]
  - name: agent_1
    position: [128.58, 691.64]
    capabilities: [gripper, sonar]
  - name: agent_2
    position: [969.69, 494.84]
    capabilities: [camera, gripper]
  - name: agent_3
    position: [350.97, 313.79]
    capabilities: [gripper]
  - name: agent_4
    position: [52.25, 463.87]
    capabilities: [camera]
  - name: agent_5
    position: [501.6, 768.09]
    capabilities: [camera, gripper, sonar]
  - name: agent_6
    position: [493.94, 282.99]
    capabilities: [camera, lidar]
  - name: agent_7
    position: [331.27, 186.94]
    capabilities: [gripper, sonar, lidar]
  - name: agent_8
    position: [820.23, 596.35]
    capabilities: [camera, gripper, sonar, lidar]
  - name: agent_9
    position: [653.3, 483.96]
    capabilities: [camera, sonar, lidar]
tasks:
  - {name: task_0, position: [906.64, 553.0], capability: lidar, duration: 21.0}
  - {name: task_1, position: [168.74, 309.74], capability: lidar, duration: 33.0}
  - {name: task_2, position: [768.24, 689.74], capability: sonar, duration: 5.0}
  - {name: task_3, position: [457.33, 569.24], capability: lidar, duration: 43.0}
  - {name: task_4, position: [235.84, 333.1], capability: camera, duration: 58.0}
  - {name: task_5, position: [782.45, 191.4], capability: sonar, duration: 50.0}
  - {name: task_6, position: [825.33, 421.18], capability: sonar, duration: 23.0}
  - {name: task_7, position: [980.74, 41.1], capability: camera, duration: 24.0}
  - {name: task_8, position: [909.2, 601.24], capability: camera, duration: 32.0}
  - {name: task_9, position: [253.93, 893.45], capability: gripper, duration: 13.0}
  - {name: task_10, position: [381.64, 560.23], capability: gripper, duration: 32.0}
  - {name: task_11, position: [894.57, 507.9], capability: sonar, duration: 55.0}
  - {name: task_12, position: [915.62, 778.45], capability: lidar, duration: 55.0}
  - {name: task_13, position: [170.46, 654.2], capability: sonar, duration: 20.0}
  - {name: task_14, position: [684.18, 299.56], capability: gripper, duration: 40.0}
  - {name: task_15, position: [132.36, 44.52], capability: camera, duration: 45.0}
  - {name: task_16, position: [848.61, 546.33], capability: sonar, duration: 8.0}
  - {name: task_17, position: [506.21, 673.63], capability: camera, duration: 26.0}
  - {name: task_18, position: [686.31, 171.02], capability: lidar, duration: 55.0}
  - {name: task_19, position: [824.43, 489.98], capability: sonar, duration: 60.0}
  - {name: task_20, position: [359.72, 428.12], capability: sonar, duration: 16.0}
  - {name: task_21, position: [351.35, 743.86], capability: lidar, duration: 43.0}
  - {name: task_22, position: [57.13, 665.97], capability: lidar, duration: 22.0}
  - {name: task_23, position: [388.36, 231.23], capability: lidar, duration: 35.0}
  - {name: task_24, position: [156.03, 137.27], capability: camera, duration: 49.0}
  - {name: task_25, position: [476.07, 129.84], capability: sonar, duration: 22.0}
  - {name: task_26, position: [101.5, 508.8], capability: camera, duration: 24.0}
  - {name: task_27, position: [681.24, 341.58], capability: lidar, duration: 6.0}
  - {name: task_28, position: [849.25, 264.69], capability: camera, duration: 10.0}
  - {name: task_29, position: [493.67, 649.45], capability: camera, duration: 29.0}
  - {name: task_30, position: [233.9, 644.22], capability: lidar, duration: 49.0}
  - {name: task_31, position: [942.41, 94.93], capability: camera, duration: 50.0}
  - {name: task_32, position: [600.13, 451.15], capability: sonar, duration: 55.0}
  - {name: task_33, position: [313.13, 998.6], capability: lidar, duration: 21.0}
  - {name: task_34, position: [131.35, 535.52], capability: gripper, duration: 35.0}
  - {name: task_35, position: [939.75, 644.21], capability: gripper, duration: 16.0}
  - {name: task_36, position: [567.16, 346.11], capability: sonar, duration: 42.0}
  - {name: task_37, position: [877.6, 340.97], capability: sonar, duration: 36.0}
  - {name: task_38, position: [307.91, 989.65], capability: camera, duration: 48.0}
  - {name: task_39, position: [721.08, 463.45], capability: camera, duration: 14.0}
  - {name: task_40, position: [39.22, 20.85], capability: gripper, duration: 32.0}
  - {name: task_41, position: [710.47, 884.34], capability: camera, duration: 31.0}
  - {name: task_42, position: [585.23, 934.06], capability: lidar, duration: 50.0}
  - {name: task_43, position: [462.62, 428.23], capability: gripper, duration: 19.0}
  - {name: task_44, position: [95.38, 273.78], capability: lidar, duration: 22.0}
  - {name: task_45, position: [704.72, 58.93], capability: gripper, duration: 26.0}
  - {name: task_46, position: [665.33, 165.14], capability: gripper, duration: 15.0}
  - {name: task_47, position: [321.24, 181.91], capability: lidar, duration: 33.0}
  - {name: task_48, position: [421.02, 808.99], capability: camera, duration: 41.0}
  - {name: task_49, position: [621.83, 702.07], capability: lidar, duration: 57.0}
