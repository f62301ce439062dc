mission:
  name: problem_205
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [836.26, 34.84]
    capabilities: [camera, gripper, sonar, lidar]
  - name: agent_1
    position: [400.13, 674.97]
    capabilities: [camera, gripper, sonar]
  - name: agent_2
    position: [376.4, 326.49]
    capabilities: [gripper]
  - name: agent_3
    position: [816.41, 915.68]
    capabilities: [camera, sonar]
  - name: agent_4
    position: [762.51, 0.58]
    capabilities: [camera, sonar, lidar]
  - name: agent_5
    position: [452.9, 749.03]
    capabilities: [gripper]
  - name: agent_6
    position: [514.75, 736.22]
    capabilities: [sonar]
  - name: agent_7
    position: [835.48, 702.68]
    capabilities: [camera, gripper, lidar]
  - name: agent_8
    position: [120.67, 429.91]
    capabilities: [camera, gripper, sonar, lidar]
  - name: agent_9
    position: [824.17, 131.99]
    capabilities: [gripper, sonar, lidar]
tasks:
  - {name: task_0, position: [6.77, 377.94], capability: gripper, duration: 26.0}
  - {name: task_1, position: [477.54, 1.56], capability: gripper, duration: 25.0}
  - {name: task_2, position: [718.24, 466.82], capability: lidar, duration: 33.0}
  - {name: task_3, position: [736.82, 755.19], capability: sonar, duration: 16.0}
  - {name: task_4, position: [645.59, 347.87], capability: lidar, duration: 24.0}
  - {name: task_5, position: [907.15, 585.2], capability: camera, duration: 45.0}
  - {name: task_6, position: [589.19, 543.03], capability: lidar, duration: 48.0}
  - {name: task_7, position: [737.79, 479.52], capability: lidar, duration: 42.0}
  - {name: task_8, position: [298.35, 17.42], capability: sonar, duration: 42.0}
  - {name: task_9, position: [116.83, 239.81], capability: camera, duration: 35.0}
  - {name: task_10, position: [798.79, 994.91], capability: camera, duration: 9.0}
  - {name: task_11, position: [985.6, 806.44], capability: sonar, duration: 14.0}
  - {name: task_12, position: [608.88, 260.95], capability: sonar, duration: 53.0}
  - {name: task_13, position: [691.59, 645.6], capability: lidar, duration: 20.0}
  - {name: task_14, position: [198.34, 776.42], capability: camera, duration: 45.0}
  - {name: task_15, position: [322.98, 748.82], capability: camera, duration: 53.0}
  - {name: task_16, position: [796.5, 151.88], capability: gripper, duration: 18.0}
  - {name: task_17, position: [354.5, 527.27], capability: sonar, duration: 47.0}
  - {name: task_18, position: [578.62, 876.91], capability: gripper, duration: 43.0}
  - {name: task_19, position: [396.32, 80.43], capability: camera, duration: 48.0}
  - {name: task_20, position: [379.9, 641.39], capability: sonar, duration: 7.0}
  - {name: task_21, position: [25.73, 614.67], capability: camera, duration: 20.0}
  - {name: task_22, position: [616.21, 404.77], capability: camera, duration: 18.0}
  - {name: task_23, position: [43.71, 251.83], capability: gripper, duration: 30.0}
  - {name: task_24, position: [848.64, 385.04], capability: lidar, duration: 10.0}
  - {name: task_25, position: [706.96, 542.16], capability: gripper, duration: 35.0}
  - {name: task_26, position: [397.71, 392.0], capability: gripper, duration: 34.0}
  - {name: task_27, position: [835.19, 8.19], capability: sonar, duration: 24.0}
  - {name: task_28, position: [925.63, 905.39], capability: camera, duration: 16.0}
  - {name: task_29, position: [853.94, 572.84], capability: lidar, duration: 6.0}
  - {name: task_30, position: [382.52, 68.07], capability: sonar, duration: 22.0}
  - {name: task_31, position: [698.79, 560.7], capability: lidar, duration: 30.0}
  - {name: task_32, position: [886.52, 191.46], capability: sonar, duration: 46.0}
  - {name: task_33, position: [260.21, 83.55], capability: camera, duration: 23.0}
  - {name: task_34, position: [584.58, 907.78], capability: gripper, duration: 8.0}
  - {name: task_35, position: [220.96, 459.92], capability: lidar, duration: 7.0}
  - {name: task_36, position: [370.48, 111.14], capability: gripper, duration: 10.0}
  - {name: task_37, position: [838.37, 871.78], capability: sonar, duration: 31.0}
  - {name: task_38, position: [591.13, 346.38], capability: sonar, duration: 43.0}
  - {name: task_39, position: [711.65, 12.88], capability: sonar, duration: 57.0}
  - {name: task_40, position: [682.16, 98.88], capability: gripper, duration: 51.0}
  - {name: task_41, position: [933.31, 37.75], capability: lidar, duration: 24.0}
  - {name: task_42, position: [203.32, 858.63], capability: camera, duration: 47.0}
  - {name: task_43, position: [610.4, 126.69], capability: lidar, duration: 39.0}
  - {name: task_44, position: [664.43, 660.81], capability: gripper, duration: 40.0}
  - {name: task_45, position: [11.26, 120.89], capability: gripper, duration: 31.0}
  - {name: task_46, position: [119.84, 948.0], capability: lidar, duration: 17.0}
  - {name: task_47, position: [701.67, 812.89], capability: sonar, duration: 26.0}
  - {name: task_48, position: [754.61, 489.92], capability: lidar, duration: 32.0}
  - {name: task_49, position: [871.82, 129.33], capability: gripper, duration: 18.0}
  - {name: task_50, position: [233.51, 214.39], capability: camera, duration: 25.0}
  - {name: task_51, position: [166.65, 328.93], capability: lidar, duration: 52.0}
  - {name: task_52, position: [887.09, 196.24], capability: lidar, duration: 9.0}
  - {name: task_53, position: [579.09, 315.94], capability: gripper, duration: 32.0}
  - {name: task_54, position: [737.13, 691.27], capability: gripper, duration: 30.0}
  - {name: task_55, position: [184.35, 266.37], capability: lidar, duration: 57.0}
  - {name: task_56, position: [613.9, 168.11], capability: gripper, duration: 13.0}
  - {name: task_57, position: [412.75, 967.08], capability: sonar, duration: 59.0}
  - {name: task_58, position: [196.78, 163.88], capability: sonar, duration: 37.0}
  - {name: task_59, position: [193.79, 706.6], capability: gripper, duration: 44.0}
  - {name: task_60, position: [326.17, 923.09], capability: lidar, duration: 37.0}
  - {name: task_61, position: [120.61, 237.95], capability: gripper, duration: 38.0}
  - {name: task_62, position: [900.14, 594.3], capability: gripper, duration: 28.0}
  - {name: task_63, position: [965.41, 98.64], capability: sonar, duration: 13.0}
  - {name: task_64, position: [893.82, 544.77], capability: camera, duration: 36.0}
  - {name: task_65, position: [167.32, 23.32], capability: sonar, duration: 8.0}
  - {name: task_66, position: [543.02, 583.24], capability: lidar, duration: 33.0}
  - {name: task_67, position: [109.54, 458.96], capability: camera, duration: 17.0}
  - {name: task_68, position: [688.92, 529.57], capability: sonar, duration: 43.0}
  - {name: task_69, position: [715.88, 750.82], capability: camera, duration: 42.0}
  - {name: task_70, position: [577.48, 351.7], capability: gripper, duration: 20.0}
  - {name: task_71, position: [472.19, 293.99], capability: lidar, duration: 5.0}
  - {name: task_72, position: [60.08, 15.68], capability: sonar, duration: 6.0}
  - {name: task_73, position: [647.07, 523.51], capability: gripper, duration: 42.0}
  - {name: task_74, position: [349.27, 960.31], capability: sonar, duration: 37.0}
  - {name: task_75, position: [302.8, 63.7], capability: camera, duration: 15.0}
  - {name: task_76, position: [330.15, 400.44], capability: sonar, duration: 51.0}
  - {name: task_77, position: [627.99, 635.73], capability: sonar, duration: 44.0}
  - {name: task_78, position: [676.17, 130.03], capability: camera, duration: 38.0}
  - {name: task_79, position: [428.71, 481.48], capability: lidar, duration: 6.0}
  - {name: task_80, position: [499.35, 31.89], capability: lidar, duration: 35.0}
  - {name: task_81, position: [43.49, 290.33], capability: sonar, duration: 48.0}
  - {name: task_82, position: [531.43, 58.26], capability: camera, duration: 34.0}
  - {name: task_83, position: [363.97, 75.51], capability: gripper, duration: 9.0}
  - {name: task_84, position: [570.0, 943.02], capability: lidar, duration: 44.0}
  - {name: task_85, position: [874.96, 503.86], capability: camera, duration: 54.0}
  - {name: task_86, position: [633.84, 881.6], capability: lidar, duration: 6.0}
  - {name: task_87, position: [275.44, 834.69], capability: gripper, duration: 20.0}
  - {name: task_88, position: [290.16, 728.33], capability: gripper, duration: 29.0}
  - {name: task_89, position: [277.82, 152.96], capability: sonar, duration: 57.0}
  - {name: task_90, position: [317.48, 634.37], capability: lidar, duration: 51.0}
  - {name: task_91, position: [37.78, 349.09], capability: sonar, duration: 58.0}
  - {name: task_92, position: [22.95, 905.31], capability: camera, duration: 33.0}
  - {name: task_93, position: [955.2, 743.76], capability: gripper, duration: 11.0}
  - {name: task_94, position: [998.42, 81.14], capability: camera, duration: 57.0}
  - {name: task_95, position: [924.01, 762.68], capability: camera, duration: 29.0}
  - {name: task_96, position: [264.91, 743.19], capability: gripper, duration: 13.0}
  - {name: task_97, position: [520.27, 118.9], capability: camera, duration: 35.0}
  - {name: task_98, position: [860.1, 599.99], capability: camera, duration: 43.0}
  - {name: task_99, position: [869.42, 689.48], capability: gripper, duration: 33.0}
