mission:
  name: problem_208
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [859.77, 555.09]
    capabilities: [camera, gripper, sonar]
  - name: agent_1
    position: [106.24, 287.59]
    capabilities: [camera, sonar, lidar]
  - name: agent_2
    position: [10.11, 933.1]
    capabilities: [gripper, lidar]
  - name: agent_3
    position: [769.45, 821.74]
    capabilities: [camera, gripper, sonar]
  - name: agent_4
    position: [468.39, 780.31]
    capabilities: [camera, gripper]
  - name: agent_5
    position: [473.05, 841.76]
    capabilities: [camera, gripper, sonar]
  - name: agent_6
    position: [277.14, 51.81]
    capabilities: [camera, gripper, lidar]
  - name: agent_7
    position: [765.78, 707.63]
    capabilities: [camera]
  - name: agent_8
    position: [74.0, 852.14]
    capabilities: [gripper, sonar, lidar]
  - name: agent_9
    position: [632.93, 841.84]
    capabilities: [sonar]
tasks:
  - {name: task_0, position: [993.18, 805.83], capability: lidar, duration: 43.0}
  - {name: task_1, position: [46.49, 755.36], capability: gripper, duration: 21.0}
  - {name: task_2, position: [398.49, 928.91], capability: camera, duration: 9.0}
  - {name: task_3, position: [707.67, 178.44], capability: gripper, duration: 8.0}
  - {name: task_4, position: [290.21, 377.29], capability: camera, duration: 16.0}
  - {name: task_5, position: [348.4, 657.91], capability: lidar, duration: 13.0}
  - {name: task_6, position: [609.32, 882.64], capability: gripper, duration: 29.0}
  - {name: task_7, position: [274.8, 391.79], capability: sonar, duration: 17.0}
  - {name: task_8, position: [537.81, 716.18], capability: sonar, duration: 52.0}
  - {name: task_9, position: [473.62, 138.57], capability: camera, duration: 28.0}
  - {name: task_10, position: [834.18, 875.66], capability: lidar, duration: 43.0}
  - {name: task_11, position: [737.46, 569.47], capability: sonar, duration: 24.0}
  - {name: task_12, position: [393.4, 683.88], capability: sonar, duration: 48.0}
  - {name: task_13, position: [872.44, 699.96], capability: camera, duration: 57.0}
  - {name: task_14, position: [436.02, 339.74], capability: gripper, duration: 9.0}
  - {name: task_15, position: [423.91, 752.09], capability: gripper, duration: 22.0}
  - {name: task_16, position: [604.35, 666.8], capability: sonar, duration: 14.0}
  - {name: task_17, position: [311.62, 467.79], capability: gripper, duration: 51.0}
  - {name: task_18, position: [208.37, 185.11], capability: camera, duration: 33.0}
  - {name: task_19, position: [499.02, 389.63], capability: gripper, duration: 33.0}
  - {name: task_20, position: [195.35, 584.68], capability: camera, duration: 17.0}
  - {name: task_21, position: [2.79, 111.73], capability: gripper, duration: 45.0}
  - {name: task_22, position: [671.15, 929.6], capability: lidar, duration: 57.0}
  - {name: task_23, position: [179.96, 240.49], capability: lidar, duration: 51.0}
  - {name: task_24, position: [5.74, 183.37], capability: gripper, duration: 36.0}
  - {name: task_25, position: [932.4, 845.94], capability: lidar, duration: 8.0}
  - {name: task_26, position: [757.64, 109.71], capability: sonar, duration: 9.0}
  - {name: task_27, position: [817.32, 991.08], capability: sonar, duration: 38.0}
  - {name: task_28, position: [873.55, 218.64], capability: lidar, duration: 23.0}
  - {name: task_29, position: [456.9, 61.6], capability: sonar, duration: 60.0}
  - {name: task_30, position: [492.3, 971.37], capability: camera, duration: 51.0}
  - {name: task_31, position: [619.55, 825.18], capability: lidar, duration: 18.0}
  - {name: task_32, position: [83.2, 776.39], capability: gripper, duration: 11.0}
  - {name: task_33, position: [399.96, 661.96], capability: camera, duration: 43.0}
  - {name: task_34, position: [574.97, 959.06], capability: gripper, duration: 23.0}
  - {name: task_35, position: [990.68, 260.15], capability: sonar, duration: 30.0}
  - {name: task_36, position: [897.45, 667.83], capability: lidar, duration: 48.0}
  - {name: task_37, position: [666.17, 11.6], capability: gripper, duration: 18.0}
  - {name: task_38, position: [185.99, 471.97], capability: camera, duration: 6.0}
  - {name: task_39, position: [704.51, 521.6], capability: camera, duration: 27.0}
  - {name: task_40, position: [635.4, 175.96], capability: camera, duration: 38.0}
  - {name: task_41, position: [664.92, 8.4], capability: gripper, duration: 29.0}
  - {name: task_42, position: [873.79, 879.72], capability: camera, duration: 57.0}
  - {name: task_43, position: [951.13, 483.78], capability: camera, duration: 9.0}
  - {name: task_44, position: [413.92, 708.25], capability: sonar, duration: 9.0}
  - {name: task_45, position: [875.02, 733.18], capability: sonar, duration: 50.0}
  - {name: task_46, position: [30.24, 973.36], capability: lidar, duration: 12.0}
  - {name: task_47, position: [824.5, 404.3], capability: camera, duration: 15.0}
  - {name: task_48, position: [21.69, 14.07], capability: camera, duration: 52.0}
  - {name: task_49, position: [803.07, 642.48], capability: lidar, duration: 36.0}
  - {name: task_50, position: [497.73, 490.57], capability: lidar, duration: 11.0}
  - {name: task_51, position: [575.63, 19.72], capability: lidar, duration: 55.0}
  - {name: task_52, position: [320.12, 601.82], capability: lidar, duration: 51.0}
  - {name: task_53, position: [813.72, 654.85], capability: lidar, duration: 54.0}
  - {name: task_54, position: [992.63, 450.41], capability: lidar, duration: 32.0}
  - {name: task_55, position: [830.47, 8.06], capability: sonar, duration: 19.0}
  - {name: task_56, position: [405.31, 987.41], capability: camera, duration: 31.0}
  - {name: task_57, position: [842.51, 859.67], capability: gripper, duration: 27.0}
  - {name: task_58, position: [624.71, 635.33], capability: sonar, duration: 40.0}
  - {name: task_59, position: [68.99, 817.67], capability: camera, duration: 37.0}
  - {name: task_60, position: [525.1, 875.2], capability: sonar, duration: 43.0}
  - {name: task_61, position: [434.88, 547.13], capability: sonar, duration: 59.0}
  - {name: task_62, position: [656.0, 483.0], capability: sonar, duration: 22.0}
  - {name: task_63, position: [303.36, 260.55], capability: gripper, duration: 52.0}
  - {name: task_64, position: [935.38, 99.04], capability: sonar, duration: 26.0}
  - {name: task_65, position: [484.43, 654.39], capability: sonar, duration: 32.0}
  - {name: task_66, position: [956.41, 640.73], capability: camera, duration: 29.0}
  - {name: task_67, position: [594.46, 81.37], capability: lidar, duration: 21.0}
  - {name: task_68, position: [678.85, 532.6], capability: lidar, duration: 26.0}
  - {name: task_69, position: [44.31, 596.85], capability: camera, duration: 47.0}
  - {name: task_70, position: [478.88, 460.3], capability: sonar, duration: 31.0}
  - {name: task_71, position: [302.45, 724.88], capability: sonar, duration: 45.0}
  - {name: task_72, position: [197.94, 625.39], capability: gripper, duration: 45.0}
  - {name: task_73, position: [203.6, 968.88], capability: camera, duration: 58.0}
  - {name: task_74, position: [26.33, 855.91], capability: camera, duration: 16.0}
  - {name: task_75, position: [382.28, 269.66], capability: gripper, duration: 37.0}
  - {name: task_76, position: [31.78, 198.81], capability: sonar, duration: 13.0}
  - {name: task_77, position: [675.05, 112.91], capability: lidar, duration: 24.0}
  - {name: task_78, position: [533.75, 811.62], capability: camera, duration: 46.0}
  - {name: task_79, position: [294.73, 676.05], capability: sonar, duration: 59.0}
  - {name: task_80, position: [824.11, 870.69], capability: camera, duration: 8.0}
  - {name: task_81, position: [327.18, 642.45], capability: gripper, duration: 52.0}
  - {name: task_82, position: [294.77, 873.34], capability: lidar, duration: 59.0}
  - {name: task_83, position: [387.35, 600.99], capability: gripper, duration: 43.0}
  - {name: task_84, position: [172.66, 47.08], capability: camera, duration: 60.0}
  - {name: task_85, position: [220.27, 589.61], capability: sonar, duration: 30.0}
  - {name: task_86, position: [974.64, 5.38], capability: lidar, duration: 29.0}
  - {name: task_87, position: [973.79, 948.66], capability: camera, duration: 29.0}
  - {name: task_88, position: [326.25, 472.18], capability: sonar, duration: 36.0}
  - {name: task_89, position: [649.8, 641.55], capability: lidar, duration: 48.0}
  - {name: task_90, position: [789.28, 70.78], capability: gripper, duration: 23.0}
  - {name: task_91, position: [427.41, 353.97], capability: lidar, duration: 50.0}
  - {name: task_92, position: [695.75, 569.47], capability: sonar, duration: 35.0}
  - {name: task_93, position: [202.18, 752.68], capability: gripper, duration: 24.0}
  - {name: task_94, position: [351.02, 343.48], capability: sonar, duration: 9.0}
  - {name: task_95, position: [841.5, 793.77], capability: lidar, duration: 18.0}
  - {name: task_96, position: [726.59, 423.75], capability: gripper, duration: 26.0}
  - {name: task_97, position: [282.38, 186.49], capability: gripper, duration: 28.0}
  - {name: task_98, position: [262.41, 794.1], capability: lidar, duration: 7.0}
  - {name: task_99, position: [957.7, 235.72], capability: camera, duration: 30.0}
