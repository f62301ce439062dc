mission:
  name: problem_107
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [501.6, 1.98]
    capabilities: [camera, sonar]
  - name: agent_1
    position: [859.28, 581.13]
    capabilities: [camera, gripper, lidar]
  - name: agent_2
    position: [712.41, 638.52]
    capabilities: [camera, gripper, sonar]
  - name: agent_3
    position: [980.19, 8.56]
    capabilities: [camera, sonar]
  - name: agent_4
    position: [967.49, 709.89]
    capabilities: [camera, gripper]
  - name: agent_5
    position: [315.87, 545.92]
    capabilities: [gripper]
  - name: agent_6
    position: [581.92, 707.26]
    capabilities: [camera, gripper, sonar, lidar]
  - name: agent_7
    position: [366.46, 533.01]
    capabilities: [camera, sonar, lidar]
  - name: agent_8
    position: [446.81, 723.81]
    capabilities: [camera, sonar, lidar]
  - name: agent_9
    position: [707.27, 147.3]
    capabilities: [camera, sonar, lidar]
tasks:
  - {name: task_0, position: [150.63, 724.13], capability: gripper, duration: 32.0}
  - {name: task_1, position: [256.98, 662.32], capability: camera, duration: 17.0}
  - {name: task_2, position: [608.41, 420.13], capability: camera, duration: 19.0}
  - {name: task_3, position: [933.19, 523.97], capability: camera, duration: 57.0}
  - {name: task_4, position: [500.22, 304.17], capability: sonar, duration: 34.0}
  - {name: task_5, position: [663.81, 471.98], capability: sonar, duration: 52.0}
  - {name: task_6, position: [297.63, 729.37], capability: camera, duration: 54.0}
  - {name: task_7, position: [120.85, 93.61], capability: gripper, duration: 11.0}
  - {name: task_8, position: [133.97, 867.45], capability: camera, duration: 53.0}
  - {name: task_9, position: [828.24, 937.18], capability: lidar, duration: 16.0}
  - {name: task_10, position: [634.38, 351.16], capability: sonar, duration: 52.0}
  - {name: task_11, position: [635.29, 641.51], capability: sonar, duration: 35.0}
  - {name: task_12, position: [734.79, 692.01], capability: gripper, duration: 36.0}
  - {name: task_13, position: [2.8, 87.35], capability: gripper, duration: 42.0}
  - {name: task_14, position: [967.55, 66.39], capability: sonar, duration: 56.0}
  - {name: task_15, position: [562.64, 928.09], capability: sonar, duration: 39.0}
  - {name: task_16, position: [8.11, 484.16], capability: sonar, duration: 26.0}
  - {name: task_17, position: [136.25, 532.63], capability: gripper, duration: 6.0}
  - {name: task_18, position: [346.13, 629.66], capability: sonar, duration: 51.0}
  - {name: task_19, position: [531.64, 550.01], capability: sonar, duration: 43.0}
  - {name: task_20, position: [549.24, 202.75], capability: camera, duration: 11.0}
  - {name: task_21, position: [595.84, 659.24], capability: lidar, duration: 17.0}
  - {name: task_22, position: [999.51, 252.38], capability: sonar, duration: 32.0}
  - {name: task_23, position: [911.67, 746.68], capability: sonar, duration: 41.0}
  - {name: task_24, position: [533.2, 174.58], capability: sonar, duration: 50.0}
  - {name: task_25, position: [357.53, 598.69], capability: lidar, duration: 55.0}
  - {name: task_26, position: [969.28, 41.08], capability: gripper, duration: 40.0}
  - {name: task_27, position: [436.32, 204.86], capability: lidar, duration: 58.0}
  - {name: task_28, position: [253.47, 686.8], capability: camera, duration: 18.0}
  - {name: task_29, position: [548.45, 643.4], capability: gripper, duration: 30.0}
  - {name: task_30, position: [375.18, 805.64], capability: lidar, duration: 52.0}
  - {name: task_31, position: [551.83, 574.41], capability: gripper, duration: 20.0}
  - {name: task_32, position: [615.1, 201.7], capability: camera, duration: 18.0}
  - {name: task_33, position: [843.95, 966.2], capability: lidar, duration: 14.0}
  - {name: task_34, position: [416.98, 346.08], capability: gripper, duration: 40.0}
  - {name: task_35, position: [969.7, 102.55], capability: gripper, duration: 49.0}
  - {name: task_36, position: [398.11, 437.35], capability: lidar, duration: 38.0}
  - {name: task_37, position: [793.05, 759.34], capability: sonar, duration: 28.0}
  - {name: task_38, position: [113.23, 727.59], capability: lidar, duration: 59.0}
  - {name: task_39, position: [816.87, 780.91], capability: gripper, duration: 10.0}
  - {name: task_40, position: [735.2, 118.39], capability: lidar, duration: 11.0}
  - {name: task_41, position: [279.97, 125.4], capability: lidar, duration: 57.0}
  - {name: task_42, position: [306.7, 881.53], capability: camera, duration: 10.0}
  - {name: task_43, position: [860.62, 508.19], capability: camera, duration: 24.0}
  - {name: task_44, position: [748.59, 184.03], capability: gripper, duration: 21.0}
  - {name: task_45, position: [804.36, 407.85], capability: lidar, duration: 41.0}
  - {name: task_46, position: [306.14, 96.32], capability: lidar, duration: 42.0}
  - {name: task_47, position: [188.2, 243.69], capability: lidar, duration: 11.0}
  - {name: task_48, position: [287.26, 761.77], capability: sonar, duration: 60.0}
  - {name: task_49, position: [435.1, 683.39], capability: gripper, duration: 39.0}
