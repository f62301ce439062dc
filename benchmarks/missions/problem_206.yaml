mission:
  name: problem_206
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [336.76, 562.94]
    capabilities: [sonar, lidar]
  - name: agent_1
    position: [716.19, 513.4]
    capabilities: [camera, sonar, lidar]
  - name: agent_2
    position: [221.2, 544.89]
    capabilities: [gripper]
  - name: agent_3
    position: [811.14, 617.81]
    capabilities: [camera, gripper, sonar, lidar]
  - name: agent_4
    position: [678.29, 226.32]
    capabilities: [camera, gripper]
  - name: agent_5
    position: [55.32, 751.41]
    capabilities: [sonar]
  - name: agent_6
    position: [334.24, 466.64]
    capabilities: [camera, lidar]
  - name: agent_7
    position: [817.54, 983.36]
    capabilities: [camera, gripper, sonar, lidar]
  - name: agent_8
    position: [829.3, 921.08]
    capabilities: [gripper, sonar, lidar]
  - name: agent_9
    position: [834.07, 361.81]
    capabilities: [gripper]
tasks:
  - {name: task_0, position: [26.9, 395.5], capability: lidar, duration: 15.0}
  - {name: task_1, position: [595.79, 163.32], capability: gripper, duration: 40.0}
  - {name: task_2, position: [957.31, 77.0], capability: lidar, duration: 10.0}
  - {name: task_3, position: [754.86, 736.86], capability: camera, duration: 16.0}
  - {name: task_4, position: [682.49, 234.29], capability: lidar, duration: 56.0}
  - {name: task_5, position: [875.2, 14.0], capability: gripper, duration: 35.0}
  - {name: task_6, position: [693.37, 329.16], capability: camera, duration: 9.0}
  - {name: task_7, position: [962.29, 716.57], capability: lidar, duration: 34.0}
  - {name: task_8, position: [730.31, 847.38], capability: sonar, duration: 22.0}
  - {name: task_9, position: [416.73, 440.11], capability: sonar, duration: 40.0}
  - {name: task_10, position: [389.7, 942.77], capability: sonar, duration: 59.0}
  - {name: task_11, position: [772.95, 891.45], capability: sonar, duration: 25.0}
  - {name: task_12, position: [258.95, 909.19], capability: lidar, duration: 32.0}
  - {name: task_13, position: [356.94, 246.54], capability: sonar, duration: 53.0}
  - {name: task_14, position: [226.04, 251.13], capability: lidar, duration: 45.0}
  - {name: task_15, position: [213.33, 93.93], capability: camera, duration: 38.0}
  - {name: task_16, position: [383.61, 17.44], capability: camera, duration: 8.0}
  - {name: task_17, position: [618.1, 684.89], capability: camera, duration: 25.0}
  - {name: task_18, position: [443.1, 651.73], capability: sonar, duration: 21.0}
  - {name: task_19, position: [80.31, 267.07], capability: gripper, duration: 57.0}
  - {name: task_20, position: [365.81, 416.59], capability: camera, duration: 52.0}
  - {name: task_21, position: [963.8, 684.43], capability: lidar, duration: 12.0}
  - {name: task_22, position: [484.46, 816.38], capability: camera, duration: 27.0}
  - {name: task_23, position: [804.95, 320.78], capability: camera, duration: 12.0}
  - {name: task_24, position: [503.2, 505.09], capability: camera, duration: 35.0}
  - {name: task_25, position: [210.73, 505.96], capability: gripper, duration: 49.0}
  - {name: task_26, position: [683.82, 172.03], capability: camera, duration: 33.0}
  - {name: task_27, position: [829.57, 808.59], capability: sonar, duration: 55.0}
  - {name: task_28, position: [949.09, 967.69], capability: camera, duration: 9.0}
  - {name: task_29, position: [328.02, 762.33], capability: gripper, duration: 12.0}
  - {name: task_30, position: [743.94, 337.22], capability: lidar, duration: 38.0}
  - {name: task_31, position: [84.91, 858.8], capability: sonar, duration: 31.0}
  - {name: task_32, position: [865.68, 190.34], capability: sonar, duration: 57.0}
  - {name: task_33, position: [263.33, 307.65], capability: lidar, duration: 17.0}
  - {name: task_34, position: [691.64, 606.17], capability: lidar, duration: 28.0}
  - {name: task_35, position: [951.98, 683.69], capability: lidar, duration: 49.0}
  - {name: task_36, position: [767.7, 819.15], capability: gripper, duration: 54.0}
  - {name: task_37, position: [348.6, 923.92], capability: camera, duration: 40.0}
  - {name: task_38, position: [968.22, 289.65], capability: lidar, duration: 34.0}
  - {name: task_39, position: [138.86, 168.01], capability: camera, duration: 54.0}
  - {name: task_40, position: [912.76, 987.26], capability: gripper, duration: 39.0}
  - {name: task_41, position: [341.51, 665.88], capability: gripper, duration: 7.0}
  - {name: task_42, position: [619.15, 37.89], capability: gripper, duration: 6.0}
  - {name: task_43, position: [998.39, 938.25], capability: sonar, duration: 27.0}
  - {name: task_44, position: [95.77, 729.42], capability: sonar, duration: 26.0}
  - {name: task_45, position: [180.53, 636.41], capability: gripper, duration: 27.0}
  - {name: task_46, position: [739.62, 468.2], capability: sonar, duration: 56.0}
  - {name: task_47, position: [342.67, 343.52], capability: camera, duration: 18.0}
  - {name: task_48, position: [556.86, 58.99], capability: gripper, duration: 10.0}
  - {name: task_49, position: [26.43, 635.63], capability: lidar, duration: 10.0}
  - {name: task_50, position: [357.46, 431.39], capability: gripper, duration: 5.0}
  - {name: task_51, position: [129.39, 273.33], capability: lidar, duration: 37.0}
  - {name: task_52, position: [658.22, 31.92], capability: lidar, duration: 32.0}
  - {name: task_53, position: [898.65, 293.68], capability: camera, duration: 41.0}
  - {name: task_54, position: [653.28, 432.99], capability: lidar, duration: 55.0}
  - {name: task_55, position: [709.71, 155.26], capability: lidar, duration: 36.0}
  - {name: task_56, position: [136.92, 541.25], capability: camera, duration: 49.0}
  - {name: task_57, position: [80.6, 216.01], capability: camera, duration: 46.0}
  - {name: task_58, position: [575.84, 746.49], capability: camera, duration: 60.0}
  - {name: task_59, position: [63.03, 682.01], capability: camera, duration: 5.0}
  - {name: task_60, position: [691.66, 630.44], capability: camera, duration: 22.0}
  - {name: task_61, position: [856.82, 305.06], capability: lidar, duration: 38.0}
  - {name: task_62, position: [10.36, 750.82], capability: lidar, duration: 8.0}
  - {name: task_63, position: [406.15, 472.91], capability: gripper, duration: 28.0}
  - {name: task_64, position: [800.64, 305.66], capability: sonar, duration: 22.0}
  - {name: task_65, position: [931.21, 165.44], capability: sonar, duration: 57.0}
  - {name: task_66, position: [95.61, 11.88], capability: lidar, duration: 58.0}
  - {name: task_67, position: [558.98, 396.17], capability: camera, duration: 27.0}
  - {name: task_68, position: [864.62, 831.44], capability: sonar, duration: 22.0}
  - {name: task_69, position: [118.93, 205.01], capability: camera, duration: 57.0}
  - {name: task_70, position: [968.96, 898.55], capability: lidar, duration: 5.0}
  - {name: task_71, position: [318.0, 336.58], capability: camera, duration: 18.0}
  - {name: task_72, position: [491.16, 149.62], capability: sonar, duration: 54.0}
  - {name: task_73, position: [651.45, 48.86], capability: sonar, duration: 48.0}
  - {name: task_74, position: [795.36, 273.2], capability: lidar, duration: 51.0}
  - {name: task_75, position: [77.59, 680.27], capability: sonar, duration: 19.0}
  - {name: task_76, position: [517.42, 430.78], capability: lidar, duration: 25.0}
  - {name: task_77, position: [868.01, 986.44], capability: gripper, duration: 41.0}
  - {name: task_78, position: [224.99, 900.41], capability: camera, duration: 50.0}
  - {name: task_79, position: [365.91, 741.13], capability: sonar, duration: 17.0}
  - {name: task_80, position: [345.0, 757.44], capability: gripper, duration: 21.0}
  - {name: task_81, position: [465.68, 575.48], capability: camera, duration: 35.0}
  - {name: task_82, position: [456.1, 483.59], capability: gripper, duration: 42.0}
  - {name: task_83, position: [896.04, 131.12], capability: camera, duration: 51.0}
  - {name: task_84, position: [961.94, 139.31], capability: lidar, duration: 49.0}
  - {name: task_85, position: [552.2, 92.79], capability: lidar, duration: 25.0}
  - {name: task_86, position: [34.39, 715.22], capability: lidar, duration: 59.0}
  - {name: task_87, position: [802.98, 738.76], capability: gripper, duration: 59.0}
  - {name: task_88, position: [669.63, 7.37], capability: sonar, duration: 21.0}
  - {name: task_89, position: [645.74, 632.69], capability: lidar, duration: 51.0}
  - {name: task_90, position: [14.68, 116.4], capability: lidar, duration: 20.0}
  - {name: task_91, position: [119.96, 1.09], capability: sonar, duration: 17.0}
  - {name: task_92, position: [708.38, 348.17], capability: sonar, duration: 59.0}
  - {name: task_93, position: [359.32, 988.35], capability: camera, duration: 58.0}
  - {name: task_94, position: [481.04, 566.95], capability: lidar, duration: 30.0}
  - {name: task_95, position: [570.64, 770.89], capability: camera, duration: 19.0}
  - {name: task_96, position: [211.66, 371.79], capability: gripper, duration: 33.0}
  - {name: task_97, position: [298.15, 839.31], capability: sonar, duration: 54.0}
  - {name: task_98, position: [22.64, 713.42], capability: sonar, duration: 45.0}
  - {name: task_99, position: [123.0, 741.32], capability: camera, duration: 15.0}
