mission:
  name: problem_204
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [249.51, 829.34]
    capabilities: [camera, gripper, sonar, lidar]
  - name: agent_1
    position: [770.94, 883.67]
    capabilities: [lidar]
  - name: agent_2
    position: [451.18, 481.12]
    capabilities: [camera, sonar, lidar]
  - name: agent_3
    position: [353.78, 136.89]
    capabilities: [sonar]
  - name: agent_4
    position: [849.92, 811.66]
    capabilities: [gripper, sonar, lidar]
  - name: agent_5
    position: [700.6, 874.49]
    capabilities: [camera, sonar, lidar]
  - name: agent_6
    position: [839.45, 547.84]
    capabilities: [camera, gripper]
  - name: agent_7
    position: [622.04, 485.61]
    capabilities: [camera, gripper, sonar, lidar]
  - name: agent_8
    position: [88.73, 973.11]
    capabilities: [camera, gripper]
  - name: agent_9
    position: [453.61, 44.22]
    capabilities: [gripper, sonar, lidar]
tasks:
  - {name: task_0, position: [632.01, 605.92], capability: lidar, duration: 20.0}
  - {name: task_1, position: [566.25, 48.18], capability: lidar, duration: 20.0}
  - {name: task_2, position: [746.26, 72.48], capability: sonar, duration: 53.0}
  - {name: task_3, position: [128.41, 808.13], capability: gripper, duration: 53.0}
  - {name: task_4, position: [200.11, 543.0], capability: lidar, duration: 33.0}
  - {name: task_5, position: [402.21, 45.24], capability: sonar, duration: 17.0}
  - {name: task_6, position: [909.73, 592.6], capability: sonar, duration: 53.0}
  - {name: task_7, position: [711.6, 745.18], capability: gripper, duration: 21.0}
  - {name: task_8, position: [853.07, 974.76], capability: camera, duration: 32.0}
  - {name: task_9, position: [765.4, 631.87], capability: gripper, duration: 48.0}
  - {name: task_10, position: [901.86, 930.62], capability: gripper, duration: 25.0}
  - {name: task_11, position: [916.34, 825.27], capability: gripper, duration: 49.0}
  - {name: task_12, position: [304.62, 862.49], capability: lidar, duration: 12.0}
  - {name: task_13, position: [415.17, 223.71], capability: camera, duration: 32.0}
  - {name: task_14, position: [943.54, 583.9], capability: gripper, duration: 11.0}
  - {name: task_15, position: [697.62, 346.63], capability: lidar, duration: 13.0}
  - {name: task_16, position: [867.98, 274.87], capability: gripper, duration: 34.0}
  - {name: task_17, position: [956.65, 815.66], capability: gripper, duration: 21.0}
  - {name: task_18, position: [64.09, 581.57], capability: gripper, duration: 47.0}
  - {name: task_19, position: [461.32, 46.12], capability: gripper, duration: 13.0}
  - {name: task_20, position: [287.4, 699.94], capability: sonar, duration: 12.0}
  - {name: task_21, position: [88.46, 768.82], capability: lidar, duration: 17.0}
  - {name: task_22, position: [105.61, 680.96], capability: lidar, duration: 51.0}
  - {name: task_23, position: [132.39, 250.34], capability: lidar, duration: 24.0}
  - {name: task_24, position: [484.92, 24.12], capability: camera, duration: 13.0}
  - {name: task_25, position: [457.04, 402.45], capability: lidar, duration: 51.0}
  - {name: task_26, position: [223.99, 84.33], capability: sonar, duration: 19.0}
  - {name: task_27, position: [823.88, 409.59], capability: lidar, duration: 18.0}
  - {name: task_28, position: [425.1, 298.76], capability: camera, duration: 49.0}
  - {name: task_29, position: [440.98, 124.17], capability: lidar, duration: 19.0}
  - {name: task_30, position: [400.36, 516.73], capability: gripper, duration: 49.0}
  - {name: task_31, position: [78.38, 386.52], capability: gripper, duration: 6.0}
  - {name: task_32, position: [309.33, 380.39], capability: gripper, duration: 22.0}
  - {name: task_33, position: [124.09, 215.51], capability: gripper, duration: 27.0}
  - {name: task_34, position: [336.75, 930.88], capability: camera, duration: 16.0}
  - {name: task_35, position: [824.9, 704.83], capability: camera, duration: 47.0}
  - {name: task_36, position: [91.24, 661.44], capability: sonar, duration: 16.0}
  - {name: task_37, position: [17.08, 651.48], capability: camera, duration: 35.0}
  - {name: task_38, position: [355.24, 238.76], capability: sonar, duration: 53.0}
  - {name: task_39, position: [394.85, 9.97], capability: lidar, duration: 21.0}
  - {name: task_40, position: [894.31, 773.72], capability: camera, duration: 19.0}
  - {name: task_41, position: [17.65, 230.52], capability: gripper, duration: 43.0}
  - {name: task_42, position: [538.67, 296.99], capability: gripper, duration: 50.0}
  - {name: task_43, position: [281.21, 662.2], capability: sonar, duration: 6.0}
  - {name: task_44, position: [340.1, 415.24], capability: gripper, duration: 39.0}
  - {name: task_45, position: [566.39, 899.89], capability: sonar, duration: 52.0}
  - {name: task_46, position: [460.11, 506.04], capability: sonar, duration: 34.0}
  - {name: task_47, position: [927.0, 460.83], capability: sonar, duration: 23.0}
  - {name: task_48, position: [521.27, 803.39], capability: camera, duration: 58.0}
  - {name: task_49, position: [121.17, 2.42], capability: camera, duration: 35.0}
  - {name: task_50, position: [347.99, 126.69], capability: sonar, duration: 52.0}
  - {name: task_51, position: [163.95, 981.27], capability: gripper, duration: 43.0}
  - {name: task_52, position: [552.01, 295.56], capability: gripper, duration: 6.0}
  - {name: task_53, position: [680.11, 164.88], capability: gripper, duration: 19.0}
  - {name: task_54, position: [666.75, 952.21], capability: lidar, duration: 12.0}
  - {name: task_55, position: [178.65, 846.03], capability: gripper, duration: 47.0}
  - {name: task_56, position: [810.61, 132.43], capability: camera, duration: 35.0}
  - {name: task_57, position: [184.47, 354.27], capability: sonar, duration: 50.0}
  - {name: task_58, position: [31.66, 741.94], capability: camera, duration: 57.0}
  - {name: task_59, position: [245.2, 138.62], capability: gripper, duration: 7.0}
  - {name: task_60, position: [518.65, 819.43], capability: sonar, duration: 56.0}
  - {name: task_61, position: [460.67, 221.1], capability: sonar, duration: 31.0}
  - {name: task_62, position: [678.47, 304.71], capability: lidar, duration: 34.0}
  - {name: task_63, position: [67.21, 871.5], capability: sonar, duration: 7.0}
  - {name: task_64, position: [245.81, 136.14], capability: lidar, duration: 27.0}
  - {name: task_65, position: [908.35, 882.84], capability: lidar, duration: 39.0}
  - {name: task_66, position: [656.9, 351.6], capability: sonar, duration: 22.0}
  - {name: task_67, position: [226.72, 496.59], capability: camera, duration: 33.0}
  - {name: task_68, position: [629.69, 286.34], capability: lidar, duration: 29.0}
  - {name: task_69, position: [780.2, 770.1], capability: gripper, duration: 28.0}
  - {name: task_70, position: [527.33, 565.7], capability: gripper, duration: 56.0}
  - {name: task_71, position: [4.26, 884.71], capability: camera, duration: 49.0}
  - {name: task_72, position: [456.3, 358.58], capability: gripper, duration: 32.0}
  - {name: task_73, position: [988.58, 963.11], capability: lidar, duration: 41.0}
  - {name: task_74, position: [51.05, 184.81], capability: sonar, duration: 24.0}
  - {name: task_75, position: [843.82, 815.16], capability: sonar, duration: 50.0}
  - {name: task_76, position: [83.26, 892.02], capability: lidar, duration: 55.0}
  - {name: task_77, position: [6.22, 329.1], capability: gripper, duration: 28.0}
  - {name: task_78, position: [700.13, 216.03], capability: gripper, duration: 45.0}
  - {name: task_79, position: [414.23, 914.28], capability: sonar, duration: 6.0}
  - {name: task_80, position: [67.35, 931.98], capability: gripper, duration: 6.0}
  - {name: task_81, position: [393.42, 682.58], capability: camera, duration: 21.0}
  - {name: task_82, position: [463.46, 688.69], capability: camera, duration: 29.0}
  - {name: task_83, position: [87.76, 693.96], capability: sonar, duration: 21.0}
  - {name: task_84, position: [236.09, 558.95], capability: camera, duration: 56.0}
  - {name: task_85, position: [914.24, 450.91], capability: camera, duration: 59.0}
  - {name: task_86, position: [487.27, 438.77], capability: lidar, duration: 34.0}
  - {name: task_87, position: [733.56, 988.36], capability: sonar, duration: 45.0}
  - {name: task_88, position: [728.64, 594.4], capability: lidar, duration: 43.0}
  - {name: task_89, position: [414.73, 733.53], capability: gripper, duration: 48.0}
  - {name: task_90, position: [600.74, 111.99], capability: lidar, duration: 11.0}
  - {name: task_91, position: [138.13, 614.98], capability: sonar, duration: 5.0}
  - {name: task_92, position: [285.06, 787.33], capability: lidar, duration: 53.0}
  - {name: task_93, position: [736.11, 66.48], capability: sonar, duration: 20.0}
  - {name: task_94, position: [639.85, 692.78], capability: camera, duration: 33.0}
  - {name: task_95, position: [682.82, 568.83], capability: sonar, duration: 9.0}
  - {name: task_96, position: [497.47, 431.67], capability: gripper, duration: 43.0}
  - {name: task_97, position: [543.27, 638.28], capability: gripper, duration: 5.0}
  - {name: task_98, position: [17.3, 426.32], capability: lidar, duration: 14.0}
  - {name: task_99, position: [793.47, 655.59], capability: gripper, duration: 20.0}
