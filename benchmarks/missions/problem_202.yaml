mission:
  name: problem_202
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [772.84, 689.28]
    capabilities: [sonar]
  - name: agent_1
    position: [837.72, 824.91]
    capabilities: [camera, gripper]
  - name: agent_2
    position: [843.27, 825.36]
    capabilities: [gripper]
  - name: agent_3
    position: [857.41, 656.53]
    capabilities: [camera, gripper, sonar, lidar]
  - name: agent_4
    position: [973.48, 774.4]
    capabilities: [camera, sonar, lidar]
  - name: agent_5
    position: [298.42, 182.69]
    capabilities: [gripper, lidar]
  - name: agent_6
    position: [901.85, 661.36]
    capabilities: [gripper, lidar]
  - name: agent_7
    position: [833.41, 575.59]
    capabilities: [camera, sonar, lidar]
  - name: agent_8
    position: [918.7, 470.55]
    capabilities: [camera, gripper, lidar]
  - name: agent_9
    position: [217.99, 372.43]
    capabilities: [camera, gripper, sonar]
tasks:
  - {name: task_0, position: [726.61, 56.77], capability: gripper, duration: 13.0}
  - {name: task_1, position: [742.55, 597.65], capability: camera, duration: 7.0}
  - {name: task_2, position: [121.3, 149.39], capability: camera, duration: 23.0}
  - {name: task_3, position: [189.31, 768.81], capability: lidar, duration: 51.0}
  - {name: task_4, position: [873.56, 225.67], capability: camera, duration: 22.0}
  - {name: task_5, position: [730.21, 20.34], capability: sonar, duration: 22.0}
  - {name: task_6, position: [499.2, 730.56], capability: sonar, duration: 21.0}
  - {name: task_7, position: [563.1, 154.11], capability: camera, duration: 58.0}
  - {name: task_8, position: [613.03, 799.15], capability: sonar, duration: 22.0}
  - {name: task_9, position: [902.8, 213.22], capability: lidar, duration: 11.0}
  - {name: task_10, position: [643.23, 351.49], capability: lidar, duration: 56.0}
  - {name: task_11, position: [446.01, 78.5], capability: sonar, duration: 22.0}
  - {name: task_12, position: [793.59, 894.42], capability: lidar, duration: 48.0}
  - {name: task_13, position: [87.42, 123.45], capability: camera, duration: 31.0}
  - {name: task_14, position: [185.35, 898.73], capability: sonar, duration: 60.0}
  - {name: task_15, position: [564.22, 328.4], capability: camera, duration: 59.0}
  - {name: task_16, position: [970.64, 867.96], capability: gripper, duration: 24.0}
  - {name: task_17, position: [870.05, 505.14], capability: lidar, duration: 7.0}
  - {name: task_18, position: [880.69, 152.15], capability: sonar, duration: 19.0}
  - {name: task_19, position: [37.59, 496.59], capability: camera, duration: 9.0}
  - {name: task_20, position: [792.33, 305.01], capability: gripper, duration: 22.0}
  - {name: task_21, position: [9.41, 53.68], capability: camera, duration: 14.0}
  - {name: task_22, position: [964.87, 796.72], capability: lidar, duration: 28.0}
  - {name: task_23, position: [245.76, 968.89], capability: lidar, duration: 59.0}
  - {name: task_24, position: [491.32, 530.91], capability: sonar, duration: 36.0}
  - {name: task_25, position: [248.71, 433.96], capability: sonar, duration: 33.0}
  - {name: task_26, position: [95.17, 490.58], capability: lidar, duration: 43.0}
  - {name: task_27, position: [842.52, 734.8], capability: gripper, duration: 19.0}
  - {name: task_28, position: [229.29, 723.51], capability: lidar, duration: 18.0}
  - {name: task_29, position: [537.93, 110.28], capability: lidar, duration: 50.0}
  - {name: task_30, position: [578.88, 431.64], capability: sonar, duration: 51.0}
  - {name: task_31, position: [378.43, 703.24], capability: gripper, duration: 52.0}
  - {name: task_32, position: [719.31, 212.39], capability: gripper, duration: 9.0}
  - {name: task_33, position: [77.78, 287.64], capability: sonar, duration: 18.0}
  - {name: task_34, position: [837.71, 190.04], capability: gripper, duration: 23.0}
  - {name: task_35, position: [834.55, 531.0], capability: sonar, duration: 48.0}
  - {name: task_36, position: [926.69, 841.41], capability: lidar, duration: 20.0}
  - {name: task_37, position: [872.18, 434.7], capability: camera, duration: 53.0}
  - {name: task_38, position: [723.35, 198.82], capability: gripper, duration: 43.0}
  - {name: task_39, position: [809.27, 195.53], capability: gripper, duration: 30.0}
  - {name: task_40, position: [147.42, 978.38], capability: camera, duration: 25.0}
  - {name: task_41, position: [626.21, 481.85], capability: camera, duration: 44.0}
  - {name: task_42, position: [709.71, 276.04], capability: camera, duration: 24.0}
  - {name: task_43, position: [672.29, 405.51], capability: lidar, duration: 49.0}
  - {name: task_44, position: [601.31, 634.57], capability: gripper, duration: 23.0}
  - {name: task_45, position: [380.32, 257.51], capability: gripper, duration: 9.0}
  - {name: task_46, position: [109.59, 94.19], capability: lidar, duration: 58.0}
  - {name: task_47, position: [815.21, 451.68], capability: sonar, duration: 55.0}
  - {name: task_48, position: [115.4, 909.31], capability: gripper, duration: 8.0}
  - {name: task_49, position: [571.78, 769.24], capability: camera, duration: 59.0}
  - {name: task_50, position: [949.0, 81.11], capability: camera, duration: 17.0}
  - {name: task_51, position: [701.71, 735.96], capability: sonar, duration: 23.0}
  - {name: task_52, position: [831.82, 450.79], capability: lidar, duration: 12.0}
  - {name: task_53, position: [231.74, 43.11], capability: sonar, duration: 54.0}
  - {name: task_54, position: [728.21, 330.42], capability: gripper, duration: 14.0}
  - {name: task_55, position: [614.77, 61.64], capability: camera, duration: 23.0}
  - {name: task_56, position: [453.72, 292.09], capability: sonar, duration: 60.0}
  - {name: task_57, position: [957.04, 687.21], capability: gripper, duration: 47.0}
  - {name: task_58, position: [535.35, 382.69], capability: lidar, duration: 44.0}
  - {name: task_59, position: [246.52, 542.63], capability: sonar, duration: 31.0}
  - {name: task_60, position: [907.94, 397.99], capability: sonar, duration: 56.0}
  - {name: task_61, position: [122.23, 314.82], capability: lidar, duration: 15.0}
  - {name: task_62, position: [438.72, 415.22], capability: gripper, duration: 28.0}
  - {name: task_63, position: [763.49, 643.98], capability: camera, duration: 5.0}
  - {name: task_64, position: [275.21, 641.43], capability: lidar, duration: 20.0}
  - {name: task_65, position: [70.51, 446.04], capability: sonar, duration: 30.0}
  - {name: task_66, position: [296.26, 240.12], capability: sonar, duration: 32.0}
  - {name: task_67, position: [175.81, 508.71], capability: sonar, duration: 37.0}
  - {name: task_68, position: [146.63, 93.19], capability: sonar, duration: 6.0}
  - {name: task_69, position: [323.41, 14.17], capability: lidar, duration: 20.0}
  - {name: task_70, position: [547.72, 909.86], capability: camera, duration: 28.0}
  - {name: task_71, position: [307.05, 450.92], capability: camera, duration: 57.0}
  - {name: task_72, position: [638.0, 906.33], capability: lidar, duration: 21.0}
  - {name: task_73, position: [909.71, 295.15], capability: lidar, duration: 21.0}
  - {name: task_74, position: [864.85, 499.99], capability: gripper, duration: 10.0}
  - {name: task_75, position: [297.0, 585.07], capability: sonar, duration: 47.0}
  - {name: task_76, position: [88.05, 414.44], capability: sonar, duration: 22.0}
  - {name: task_77, position: [469.92, 108.54], capability: gripper, duration: 21.0}
  - {name: task_78, position: [322.26, 875.25], capability: gripper, duration: 57.0}
  - {name: task_79, position: [671.78, 855.61], capability: gripper, duration: 18.0}
  - {name: task_80, position: [188.5, 172.38], capability: camera, duration: 53.0}
  - {name: task_81, position: [824.18, 906.42], capability: gripper, duration: 7.0}
  - {name: task_82, position: [13.54, 709.01], capability: lidar, duration: 23.0}
  - {name: task_83, position: [495.73, 57.01], capability: gripper, duration: 56.0}
  - {name: task_84, position: [953.94, 371.48], capability: lidar, duration: 16.0}
  - {name: task_85, position: [419.39, 486.67], capability: camera, duration: 16.0}
  - {name: task_86, position: [460.06, 519.23], capability: sonar, duration: 13.0}
  - {name: task_87, position: [91.62, 584.11], capability: gripper, duration: 58.0}
  - {name: task_88, position: [475.28, 292.34], capability: lidar, duration: 45.0}
  - {name: task_89, position: [500.97, 504.71], capability: sonar, duration: 40.0}
  - {name: task_90, position: [620.58, 696.62], capability: camera, duration: 28.0}
  - {name: task_91, position: [426.47, 142.43], capability: sonar, duration: 43.0}
  - {name: task_92, position: [16.55, 758.24], capability: camera, duration: 34.0}
  - {name: task_93, position: [298.73, 360.28], capability: sonar, duration: 29.0}
  - {name: task_94, position: [385.99, 679.22], capability: sonar, duration: 45.0}
  - {name: task_95, position: [443.93, 480.93], capability: gripper, duration: 38.0}
  - {name: task_96, position: [627.24, 790.43], capability: gripper, duration: 19.0}
  - {name: task_97, position: [314.04, 638.15], capability: gripper, duration: 6.0}
  - {name: task_98, position: [851.4, 602.96], capability: gripper, duration: 15.0}
  - {name: task_99, position: [21.59, 245.96], capability: gripper, duration: 8.0}
