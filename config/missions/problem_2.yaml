mission:
  name: problem_2
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [102.18, 725.52]
    capabilities: [camera, lidar]
  - name: agent_1
    position: [647.13, 219.05]
    capabilities: [lidar]
  - name: agent_2
    position: [680.49, 960.76]
    capabilities: [gripper]
  - name: agent_3
    position: [395.62, 390.63]
    capabilities: [camera, gripper, sonar]
  - name: agent_4
    position: [621.29, 534.71]
    capabilities: [camera, gripper, sonar]
  - name: agent_5
    position: [428.7, 339.77]
    capabilities: [gripper, sonar, lidar]
  - name: agent_6
    position: [34.93, 634.59]
    capabilities: [camera, gripper]
  - name: agent_7
    position: [289.72, 641.82]
    capabilities: [lidar]
  - name: agent_8
    position: [241.68, 850.07]
    capabilities: [camera, sonar, lidar]
  - name: agent_9
    position: [175.43, 202.46]
    capabilities: [camera, lidar]
tasks:
  - {name: task_0, position: [274.52, 951.24], capability: sonar, duration: 26.0}
  - {name: task_1, position: [720.51, 518.04], capability: lidar, duration: 14.0}
  - {name: task_2, position: [975.16, 62.34], capability: gripper, duration: 14.0}
  - {name: task_3, position: [351.02, 457.69], capability: gripper, duration: 30.0}
  - {name: task_4, position: [512.3, 593.71], capability: lidar, duration: 7.0}
  - {name: task_5, position: [758.12, 77.58], capability: gripper, duration: 50.0}
  - {name: task_6, position: [583.37, 488.68], capability: lidar, duration: 48.0}
  - {name: task_7, position: [169.22, 763.12], capability: lidar, duration: 18.0}
  - {name: task_8, position: [931.96, 911.57], capability: camera, duration: 49.0}
  - {name: task_9, position: [996.24, 765.59], capability: lidar, duration: 33.0}
  - {name: task_10, position: [967.69, 922.75], capability: lidar, duration: 36.0}
  - {name: task_11, position: [856.77, 209.7], capability: sonar, duration: 38.0}
  - {name: task_12, position: [147.33, 248.43], capability: camera, duration: 34.0}
  - {name: task_13, position: [881.64, 363.65], capability: camera, duration: 16.0}
  - {name: task_14, position: [307.78, 495.14], capability: gripper, duration: 28.0}
  - {name: task_15, position: [620.6, 914.84], capability: sonar, duration: 29.0}
  - {name: task_16, position: [298.98, 460.42], capability: sonar, duration: 39.0}
  - {name: task_17, position: [465.29, 598.33], capability: lidar, duration: 35.0}
  - {name: task_18, position: [849.82, 77.41], capability: camera, duration: 58.0}
  - {name: task_19, position: [296.09, 752.0], capability: sonar, duration: 57.0}
  - {name: task_20, position: [272.83, 531.62], capability: camera, duration: 54.0}
  - {name: task_21, position: [972.21, 349.85], capability: sonar, duration: 45.0}
  - {name: task_22, position: [814.95, 25.77], capability: camera, duration: 52.0}
  - {name: task_23, position: [725.99, 43.16], capability: lidar, duration: 53.0}
  - {name: task_24, position: [531.09, 71.75], capability: lidar, duration: 54.0}
  - {name: task_25, position: [737.18, 880.91], capability: gripper, duration: 21.0}
  - {name: task_26, position: [223.12, 181.6], capability: camera, duration: 34.0}
  - {name: task_27, position: [707.87, 810.32], capability: sonar, duration: 6.0}
  - {name: task_28, position: [147.33, 469.28], capability: gripper, duration: 42.0}
  - {name: task_29, position: [309.5, 671.69], capability: camera, duration: 43.0}
  - {name: task_30, position: [955.79, 485.96], capability: gripper, duration: 16.0}
  - {name: task_31, position: [887.66, 220.9], capability: lidar, duration: 16.0}
  - {name: task_32, position: [666.38, 726.59], capability: sonar, duration: 5.0}
  - {name: task_33, position: [261.0, 313.64], capability: gripper, duration: 52.0}
  - {name: task_34, position: [782.06, 123.87], capability: sonar, duration: 38.0}
  - {name: task_35, position: [671.94, 226.86], capability: sonar, duration: 16.0}
  - {name: task_36, position: [825.43, 94.81], capability: sonar, duration: 27.0}
  - {name: task_37, position: [250.4, 240.41], capability: camera, duration: 21.0}
  - {name: task_38, position: [229.87, 517.71], capability: gripper, duration: 32.0}
  - {name: task_39, position: [7.06, 154.6], capability: gripper, duration: 30.0}
  - {name: task_40, position: [336.76, 300.6], capability: gripper, duration: 27.0}
  - {name: task_41, position: [270.63, 781.54], capability: lidar, duration: 14.0}
  - {name: task_42, position: [547.46, 881.09], capability: gripper, duration: 60.0}
  - {name: task_43, position: [90.96, 595.7], capability: lidar, duration: 39.0}
  - {name: task_44, position: [91.78, 113.27], capability: sonar, duration: 22.0}
  - {name: task_45, position: [59.5, 630.29], capability: camera, duration: 49.0}
  - {name: task_46, position: [686.17, 349.37], capability: lidar, duration: 20.0}
  - {name: task_47, position: [17.94, 336.52], capability: camera, duration: 49.0}
  - {name: task_48, position: [877.16, 502.63], capability: camera, duration: 5.0}
  - {name: task_49, position: [955.45, 862.29], capability: sonar, duration: 47.0}
  - {name: task_50, position: [856.57, 761.11], capability: sonar, duration: 20.0}
  - {name: task_51, position: [509.52, 297.94], capability: camera, duration: 10.0}
  - {name: task_52, position: [420.81, 308.65], capability: camera, duration: 18.0}
  - {name: task_53, position: [716.6, 135.63], capability: camera, duration: 12.0}
  - {name: task_54, position: [157.45, 351.19], capability: lidar, duration: 22.0}
  - {name: task_55, position: [533.16, 269.97], capability: sonar, duration: 48.0}
  - {name: task_56, position: [978.67, 249.83], capability: sonar, duration: 34.0}
  - {name: task_57, position: [349.16, 176.0], capability: gripper, duration: 25.0}
  - {name: task_58, position: [376.16, 247.68], capability: sonar, duration: 48.0}
  - {name: task_59, position: [349.29, 238.22], capability: gripper, duration: 58.0}
  - {name: task_60, position: [633.25, 372.32], capability: camera, duration: 41.0}
  - {name: task_61, position: [877.07, 930.16], capability: camera, duration: 46.0}
  - {name: task_62, position: [275.02, 922.22], capability: lidar, duration: 20.0}
  - {name: task_63, position: [715.58, 884.04], capability: lidar, duration: 44.0}
  - {name: task_64, position: [778.18, 257.7], capability: gripper, duration: 38.0}
  - {name: task_65, position: [204.64, 847.69], capability: gripper, duration: 26.0}
  - {name: task_66, position: [267.12, 673.64], capability: lidar, duration: 25.0}
  - {name: task_67, position: [428.02, 997.42], capability: lidar, duration: 16.0}
  - {name: task_68, position: [694.54, 436.24], capability: lidar, duration: 32.0}
  - {name: task_69, position: [408.27, 575.34], capability: sonar, duration: 17.0}
  - {name: task_70, position: [65.05, 575.63], capability: gripper, duration: 10.0}
  - {name: task_71, position: [689.91, 704.68], capability: camera, duration: 42.0}
  - {name: task_72, position: [326.99, 525.83], capability: lidar, duration: 14.0}
  - {name: task_73, position: [289.49, 175.97], capability: camera, duration: 51.0}
  - {name: task_74, position: [720.95, 225.36], capability: sonar, duration: 47.0}
  - {name: task_75, position: [675.83, 151.72], capability: sonar, duration: 31.0}
  - {name: task_76, position: [558.18, 518.27], capability: sonar, duration: 44.0}
  - {name: task_77, position: [189.14, 404.59], capability: gripper, duration: 50.0}
  - {name: task_78, position: [207.93, 48.34], capability: gripper, duration: 57.0}
  - {name: task_79, position: [379.86, 378.02], capability: sonar, duration: 14.0}
  - {name: task_80, position: [31.12, 920.2], capability: sonar, duration: 56.0}
  - {name: task_81, position: [97.82, 909.55], capability: camera, duration: 13.0}
  - {name: task_82, position: [506.23, 905.83], capability: gripper, duration: 41.0}
  - {name: task_83, position: [575.88, 784.6], capability: camera, duration: 9.0}
  - {name: task_84, position: [527.66, 749.86], capability: gripper, duration: 50.0}
  - {name: task_85, position: [875.03, 6.68], capability: camera, duration: 55.0}
  - {name: task_86, position: [93.79, 643.72], capability: sonar, duration: 28.0}
  - {name: task_87, position: [450.72, 498.24], capability: lidar, duration: 42.0}
  - {name: task_88, position: [43.99, 813.69], capability: gripper, duration: 33.0}
  - {name: task_89, position: [306.94, 618.49], capability: gripper, duration: 44.0}
  - {name: task_90, position: [800.41, 972.11], capability: gripper, duration: 59.0}
  - {name: task_91, position: [731.6, 538.16], capability: camera, duration: 58.0}
  - {name: task_92, position: [633.76, 914.34], capability: camera, duration: 35.0}
  - {name: task_93, position: [824.22, 519.07], capability: gripper, duration: 21.0}
  - {name: task_94, position: [752.27, 199.97], capability: gripper, duration: 36.0}
  - {name: task_95, position: [137.87, 765.07], capability: sonar, duration: 19.0}
  - {name: task_96, position: [75.15, 163.6], capability: lidar, duration: 35.0}
  - {name: task_97, position: [834.69, 57.01], capability: lidar, duration: 22.0}
  - {name: task_98, position: [354.58, 936.38], capability: sonar, duration: 41.0}
  - {name: task_99, position: [126.14, 678.81], capability: sonar, duration: 54.0}
