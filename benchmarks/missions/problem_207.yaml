mission:
  name: problem_207
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [46.77, 536.52]
    capabilities: [gripper, sonar, lidar]
  - name: agent_1
    position: [761.56, 494.49]
    capabilities: [gripper, sonar]
  - name: agent_2
    position: [920.2, 410.21]
    capabilities: [camera, gripper]
  - name: agent_3
    position: [762.24, 180.6]
    capabilities: [gripper]
  - name: agent_4
    position: [910.96, 53.29]
    capabilities: [camera, lidar]
  - name: agent_5
    position: [863.03, 136.95]
    capabilities: [camera, sonar, lidar]
  - name: agent_6
    position: [403.84, 528.54]
    capabilities: [gripper, lidar]
  - name: agent_7
    position: [370.16, 36.19]
    capabilities: [camera, lidar]
  - name: agent_8
    position: [722.44, 461.46]
    capabilities: [camera, sonar]
  - name: agent_9
    position: [15.45, 529.9]
    capabilities: [camera, sonar, lidar]
tasks:
  - {name: task_0, position: [583.15, 954.6], capability: lidar, duration: 43.0}
  - {name: task_1, position: [337.73, 724.48], capability: lidar, duration: 56.0}
  - {name: task_2, position: [902.81, 162.77], capability: camera, duration: 36.0}
  - {name: task_3, position: [763.8, 711.24], capability: camera, duration: 6.0}
  - {name: task_4, position: [737.59, 951.87], capability: camera, duration: 49.0}
  - {name: task_5, position: [686.81, 254.41], capability: sonar, duration: 20.0}
  - {name: task_6, position: [537.32, 988.4], capability: sonar, duration: 24.0}
  - {name: task_7, position: [470.67, 374.76], capability: gripper, duration: 31.0}
  - {name: task_8, position: [792.44, 513.45], capability: sonar, duration: 49.0}
  - {name: task_9, position: [929.32, 6.48], capability: gripper, duration: 33.0}
  - {name: task_10, position: [755.89, 644.21], capability: camera, duration: 28.0}
  - {name: task_11, position: [594.84, 397.5], capability: gripper, duration: 54.0}
  - {name: task_12, position: [715.52, 895.05], capability: sonar, duration: 12.0}
  - {name: task_13, position: [69.33, 481.3], capability: camera, duration: 47.0}
  - {name: task_14, position: [898.65, 747.14], capability: camera, duration: 46.0}
  - {name: task_15, position: [34.42, 677.65], capability: lidar, duration: 15.0}
  - {name: task_16, position: [242.64, 203.88], capability: gripper, duration: 9.0}
  - {name: task_17, position: [922.06, 283.64], capability: gripper, duration: 11.0}
  - {name: task_18, position: [691.77, 926.07], capability: sonar, duration: 51.0}
  - {name: task_19, position: [764.43, 123.68], capability: gripper, duration: 29.0}
  - {name: task_20, position: [535.57, 57.82], capability: gripper, duration: 39.0}
  - {name: task_21, position: [873.0, 368.82], capability: gripper, duration: 55.0}
  - {name: task_22, position: [311.06, 844.66], capability: camera, duration: 23.0}
  - {name: task_23, position: [358.08, 577.56], capability: sonar, duration: 48.0}
  - {name: task_24, position: [773.98, 347.12], capability: gripper, duration: 19.0}
  - {name: task_25, position: [152.85, 531.21], capability: lidar, duration: 49.0}
  - {name: task_26, position: [0.59, 249.21], capability: gripper, duration: 26.0}
  - {name: task_27, position: [781.14, 625.67], capability: camera, duration: 51.0}
  - {name: task_28, position: [831.4, 241.87], capability: lidar, duration: 5.0}
  - {name: task_29, position: [845.67, 301.88], capability: sonar, duration: 47.0}
  - {name: task_30, position: [232.82, 892.48], capability: lidar, duration: 31.0}
  - {name: task_31, position: [771.8, 210.12], capability: gripper, duration: 14.0}
  - {name: task_32, position: [77.44, 160.83], capability: camera, duration: 51.0}
  - {name: task_33, position: [85.62, 105.18], capability: gripper, duration: 33.0}
  - {name: task_34, position: [112.15, 504.86], capability: sonar, duration: 17.0}
  - {name: task_35, position: [103.8, 367.09], capability: gripper, duration: 16.0}
  - {name: task_36, position: [680.5, 631.71], capability: camera, duration: 45.0}
  - {name: task_37, position: [289.65, 190.51], capability: gripper, duration: 24.0}
  - {name: task_38, position: [696.89, 884.67], capability: gripper, duration: 19.0}
  - {name: task_39, position: [671.83, 392.69], capability: sonar, duration: 31.0}
  - {name: task_40, position: [124.81, 726.72], capability: lidar, duration: 6.0}
  - {name: task_41, position: [792.11, 816.92], capability: sonar, duration: 31.0}
  - {name: task_42, position: [92.9, 945.38], capability: sonar, duration: 29.0}
  - {name: task_43, position: [830.22, 561.59], capability: gripper, duration: 22.0}
  - {name: task_44, position: [695.33, 702.82], capability: lidar, duration: 46.0}
  - {name: task_45, position: [251.82, 389.67], capability: gripper, duration: 53.0}
  - {name: task_46, position: [567.65, 123.9], capability: camera, duration: 7.0}
  - {name: task_47, position: [235.83, 0.02], capability: camera, duration: 10.0}
  - {name: task_48, position: [266.65, 636.62], capability: lidar, duration: 22.0}
  - {name: task_49, position: [127.75, 889.8], capability: camera, duration: 50.0}
  - {name: task_50, position: [973.31, 269.42], capability: gripper, duration: 27.0}
  - {name: task_51, position: [914.38, 298.63], capability: gripper, duration: 28.0}
  - {name: task_52, position: [561.1, 517.01], capability: gripper, duration: 23.0}
  - {name: task_53, position: [490.59, 698.2], capability: camera, duration: 19.0}
  - {name: task_54, position: [490.48, 262.02], capability: sonar, duration: 40.0}
  - {name: task_55, position: [948.94, 406.92], capability: gripper, duration: 29.0}
  - {name: task_56, position: [506.7, 65.75], capability: lidar, duration: 60.0}
  - {name: task_57, position: [350.99, 472.27], capability: lidar, duration: 5.0}
  - {name: task_58, position: [18.37, 976.79], capability: gripper, duration: 56.0}
  - {name: task_59, position: [163.68, 197.85], capability: gripper, duration: 20.0}
  - {name: task_60, position: [593.55, 151.03], capability: sonar, duration: 21.0}
  - {name: task_61, position: [399.39, 121.89], capability: lidar, duration: 42.0}
  - {name: task_62, position: [328.34, 777.5], capability: gripper, duration: 49.0}
  - {name: task_63, position: [628.6, 330.58], capability: lidar, duration: 54.0}
  - {name: task_64, position: [712.15, 764.8], capability: gripper, duration: 58.0}
  - {name: task_65, position: [966.11, 256.9], capability: sonar, duration: 56.0}
  - {name: task_66, position: [157.34, 901.04], capability: gripper, duration: 52.0}
  - {name: task_67, position: [898.38, 153.35], capability: lidar, duration: 34.0}
  - {name: task_68, position: [189.15, 283.63], capability: camera, duration: 55.0}
  - {name: task_69, position: [329.99, 303.94], capability: sonar, duration: 37.0}
  - {name: task_70, position: [925.89, 390.91], capability: lidar, duration: 28.0}
  - {name: task_71, position: [5.37, 952.97], capability: lidar, duration: 13.0}
  - {name: task_72, position: [796.33, 804.97], capability: gripper, duration: 43.0}
  - {name: task_73, position: [969.22, 619.49], capability: lidar, duration: 12.0}
  - {name: task_74, position: [944.16, 750.58], capability: lidar, duration: 12.0}
  - {name: task_75, position: [783.91, 686.26], capability: lidar, duration: 42.0}
  - {name: task_76, position: [302.1, 242.01], capability: gripper, duration: 33.0}
  - {name: task_77, position: [47.35, 527.84], capability: gripper, duration: 6.0}
  - {name: task_78, position: [651.68, 994.44], capability: gripper, duration: 23.0}
  - {name: task_79, position: [546.46, 434.13], capability: lidar, duration: 44.0}
  - {name: task_80, position: [944.81, 509.59], capability: gripper, duration: 49.0}
  - {name: task_81, position: [179.16, 399.2], capability: lidar, duration: 59.0}
  - {name: task_82, position: [190.03, 598.22], capability: gripper, duration: 54.0}
  - {name: task_83, position: [903.38, 945.79], capability: gripper, duration: 55.0}
  - {name: task_84, position: [574.57, 580.07], capability: lidar, duration: 27.0}
  - {name: task_85, position: [962.04, 480.89], capability: gripper, duration: 52.0}
  - {name: task_86, position: [923.87, 68.98], capability: camera, duration: 15.0}
  - {name: task_87, position: [868.07, 43.2], capability: sonar, duration: 54.0}
  - {name: task_88, position: [498.01, 25.69], capability: gripper, duration: 42.0}
  - {name: task_89, position: [414.63, 430.0], capability: camera, duration: 57.0}
  - {name: task_90, position: [959.18, 871.58], capability: gripper, duration: 10.0}
  - {name: task_91, position: [968.75, 782.12], capability: camera, duration: 37.0}
  - {name: task_92, position: [167.38, 278.24], capability: lidar, duration: 30.0}
  - {name: task_93, position: [126.64, 600.21], capability: lidar, duration: 44.0}
  - {name: task_94, position: [189.05, 787.88], capability: sonar, duration: 38.0}
  - {name: task_95, position: [292.51, 198.17], capability: lidar, duration: 40.0}
  - {name: task_96, position: [655.22, 82.53], capability: gripper, duration: 55.0}
  - {name: task_97, position: [94.03, 659.06], capability: lidar, duration: 38.0}
  - {name: task_98, position: [831.41, 305.99], capability: camera, duration: 34.0}
  - {name: task_99, position: [496.85, 644.21], capability: camera, duration: 18.0}
