mission:
  name: problem_303
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [1.9, 172.89]
    capabilities: [camera, lidar]
  - name: agent_1
    position: [640.84, 959.51]
    capabilities: [camera, gripper, lidar]
  - name: agent_2
    position: [669.92, 74.61]
    capabilities: [camera, sonar]
  - name: agent_3
    position: [184.81, 911.47]
    capabilities: [gripper, sonar]
  - name: agent_4
    position: [499.38, 880.2]
    capabilities: [camera]
  - name: agent_5
    position: [371.41, 390.54]
    capabilities: [gripper, lidar]
  - name: agent_6
    position: [312.44, 949.01]
    capabilities: [gripper, lidar]
  - name: agent_7
    position: [484.51, 190.27]
    capabilities: [camera]
  - name: agent_8
    position: [103.05, 624.19]
    capabilities: [sonar, lidar]
  - name: agent_9
    position: [878.51, 804.05]
    capabilities: [camera, gripper, sonar]
tasks:
  - {name: task_0, position: [342.34, 590.06], capability: lidar, duration: 24.0}
  - {name: task_1, position: [939.49, 221.51], capability: sonar, duration: 43.0}
  - {name: task_2, position: [395.4, 765.49], capability: camera, duration: 51.0}
  - {name: task_3, position: [525.74, 306.39], capability: lidar, duration: 16.0}
  - {name: task_4, position: [477.15, 532.18], capability: sonar, duration: 43.0}
  - {name: task_5, position: [239.16, 206.86], capability: sonar, duration: 51.0}
  - {name: task_6, position: [889.35, 383.62], capability: lidar, duration: 15.0}
  - {name: task_7, position: [749.57, 422.34], capability: lidar, duration: 30.0}
  - {name: task_8, position: [479.18, 818.17], capability: gripper, duration: 40.0}
  - {name: task_9, position: [674.71, 14.73], capability: sonar, duration: 29.0}
  - {name: task_10, position: [718.24, 415.19], capability: gripper, duration: 37.0}
  - {name: task_11, position: [926.37, 963.18], capability: lidar, duration: 14.0}
  - {name: task_12, position: [505.45, 471.69], capability: sonar, duration: 38.0}
  - {name: task_13, position: [748.81, 534.66], capability: lidar, duration: 15.0}
  - {name: task_14, position: [8.53, 565.69], capability: camera, duration: 27.0}
  - {name: task_15, position: [363.84, 896.35], capability: lidar, duration: 43.0}
  - {name: task_16, position: [817.44, 314.18], capability: gripper, duration: 35.0}
  - {name: task_17, position: [892.22, 851.75], capability: camera, duration: 56.0}
  - {name: task_18, position: [17.8, 871.82], capability: gripper, duration: 25.0}
  - {name: task_19, position: [144.08, 648.08], capability: lidar, duration: 59.0}
  - {name: task_20, position: [874.43, 592.94], capability: sonar, duration: 46.0}
  - {name: task_21, position: [39.43, 849.18], capability: lidar, duration: 5.0}
  - {name: task_22, position: [573.44, 174.17], capability: sonar, duration: 41.0}
  - {name: task_23, position: [539.64, 58.13], capability: sonar, duration: 27.0}
  - {name: task_24, position: [385.27, 368.57], capability: gripper, duration: 48.0}
  - {name: task_25, position: [240.31, 81.36], capability: camera, duration: 25.0}
  - {name: task_26, position: [553.12, 757.71], capability: sonar, duration: 40.0}
  - {name: task_27, position: [715.53, 966.95], capability: camera, duration: 24.0}
  - {name: task_28, position: [465.13, 592.59], capability: sonar, duration: 45.0}
  - {name: task_29, position: [434.76, 511.94], capability: gripper, duration: 30.0}
  - {name: task_30, position: [791.44, 94.17], capability: camera, duration: 56.0}
  - {name: task_31, position: [769.12, 403.19], capability: lidar, duration: 48.0}
  - {name: task_32, position: [24.25, 404.38], capability: camera, duration: 12.0}
  - {name: task_33, position: [431.25, 834.98], capability: gripper, duration: 42.0}
  - {name: task_34, position: [489.0, 428.35], capability: camera, duration: 51.0}
  - {name: task_35, position: [296.41, 651.37], capability: gripper, duration: 54.0}
  - {name: task_36, position: [530.57, 376.68], capability: gripper, duration: 41.0}
  - {name: task_37, position: [208.93, 486.47], capability: sonar, duration: 26.0}
  - {name: task_38, position: [703.0, 45.49], capability: lidar, duration: 28.0}
  - {name: task_39, position: [438.44, 892.94], capability: gripper, duration: 11.0}
  - {name: task_40, position: [481.3, 525.73], capability: gripper, duration: 45.0}
  - {name: task_41, position: [834.86, 967.59], capability: gripper, duration: 44.0}
  - {name: task_42, position: [310.11, 675.71], capability: lidar, duration: 26.0}
  - {name: task_43, position: [675.08, 233.87], capability: camera, duration: 17.0}
  - {name: task_44, position: [727.31, 520.56], capability: lidar, duration: 34.0}
  - {name: task_45, position: [159.61, 1.59], capability: camera, duration: 40.0}
  - {name: task_46, position: [520.43, 113.33], capability: lidar, duration: 44.0}
  - {name: task_47, position: [382.98, 378.76], capability: sonar, duration: 31.0}
  - {name: task_48, position: [599.42, 933.43], capability: camera, duration: 21.0}
  - {name: task_49, position: [105.33, 66.29], capability: sonar, duration: 36.0}
  - {name: task_50, position: [61.85, 30.71], capability: gripper, duration: 29.0}
  - {name: task_51, position: [105.21, 644.52], capability: camera, duration: 17.0}
  - {name: task_52, position: [757.45, 514.08], capability: sonar, duration: 21.0}
  - {name: task_53, position: [658.49, 753.32], capability: sonar, duration: 32.0}
  - {name: task_54, position: [8.64, 176.23], capability: sonar, duration: 24.0}
  - {name: task_55, position: [624.93, 34.2], capability: lidar, duration: 22.0}
  - {name: task_56, position: [973.33, 368.09], capability: camera, duration: 53.0}
  - {name: task_57, position: [322.4, 235.42], capability: lidar, duration: 23.0}
  - {name: task_58, position: [862.94, 289.0], capability: lidar, duration: 10.0}
  - {name: task_59, position: [816.68, 153.14], capability: lidar, duration: 19.0}
  - {name: task_60, position: [753.84, 387.74], capability: lidar, duration: 7.0}
  - {name: task_61, position: [981.02, 974.57], capability: gripper, duration: 14.0}
  - {name: task_62, position: [264.39, 470.94], capability: camera, duration: 17.0}
  - {name: task_63, position: [353.42, 832.53], capability: gripper, duration: 50.0}
  - {name: task_64, position: [360.03, 89.07], capability: lidar, duration: 60.0}
  - {name: task_65, position: [858.6, 303.4], capability: camera, duration: 46.0}
  - {name: task_66, position: [575.16, 860.16], capability: lidar, duration: 11.0}
  - {name: task_67, position: [178.43, 147.74], capability: camera, duration: 58.0}
  - {name: task_68, position: [402.87, 544.66], capability: sonar, duration: 13.0}
  - {name: task_69, position: [460.09, 615.61], capability: lidar, duration: 56.0}
  - {name: task_70, position: [38.55, 488.8], capability: sonar, duration: 11.0}
  - {name: task_71, position: [422.32, 153.13], capability: lidar, duration: 25.0}
  - {name: task_72, position: [231.01, 680.72], capability: sonar, duration: 48.0}
  - {name: task_73, position: [431.11, 752.23], capability: camera, duration: 39.0}
  - {name: task_74, position: [516.17, 431.16], capability: camera, duration: 33.0}
  - {name: task_75, position: [533.09, 461.94], capability: lidar, duration: 47.0}
  - {name: task_76, position: [65.84, 156.37], capability: sonar, duration: 44.0}
  - {name: task_77, position: [374.5, 298.19], capability: sonar, duration: 8.0}
  - {name: task_78, position: [740.31, 919.94], capability: gripper, duration: 20.0}
  - {name: task_79, position: [532.33, 976.34], capability: lidar, duration: 16.0}
  - {name: task_80, position: [21.2, 721.43], capability: gripper, duration: 58.0}
  - {name: task_81, position: [763.29, 701.56], capability: gripper, duration: 18.0}
  - {name: task_82, position: [286.92, 473.91], capability: lidar, duration: 50.0}
  - {name: task_83, position: [960.49, 88.06], capability: camera, duration: 39.0}
  - {name: task_84, position: [465.73, 531.59], capability: sonar, duration: 45.0}
  - {name: task_85, position: [657.55, 392.02], capability: lidar, duration: 28.0}
  - {name: task_86, position: [9.75, 489.18], capability: camera, duration: 41.0}
  - {name: task_87, position: [130.12, 104.77], capability: camera, duration: 18.0}
  - {name: task_88, position: [185.27, 688.31], capability: gripper, duration: 11.0}
  - {name: task_89, position: [444.45, 3.7], capability: gripper, duration: 10.0}
  - {name: task_90, position: [161.68, 650.03], capability: camera, duration: 41.0}
  - {name: task_91, position: [725.88, 43.08], capability: gripper, duration: 34.0}
  - {name: task_92, position: [669.93, 132.65], capability: gripper, duration: 29.0}
  - {name: task_93, position: [680.27, 742.25], capability: camera, duration: 43.0}
  - {name: task_94, position: [616.6, 261.6], capability: lidar, duration: 21.0}
  - {name: task_95, position: [565.82, 499.13], capability: gripper, duration: 50.0}
  - {name: task_96, position: [347.32, 690.91], capability: lidar, duration: 52.0}
  - {name: task_97, position: [586.45, 248.85], capability: gripper, duration: 38.0}
  - {name: task_98, position: [499.43, 312.88], capability: gripper, duration: 34.0}
  - {name: task_99, position: [64.44, 509.58], capability: gripper, duration: 32.0}
  - {name: task_100, position: [738.79, 268.01], capability: lidar, duration: 23.0}
  - {name: task_101, position: [642.52, 246.04], capability: lidar, duration: 9.0}
  - {name: task_102, position: [255.39, 438.47], capability: lidar, duration: 26.0}
  - {name: task_103, position: [782.64, 870.88], capability: sonar, duration: 18.0}
  - {name: task_104, position: [172.86, 864.23], capability: camera, duration: 36.0}
  - {name: task_105, position: [882.4, 847.26], capability: camera, duration: 38.0}
  - {name: task_106, position: [753.99, 657.85], capability: gripper, duration: 30.0}
  - {name: task_107, position: [373.58, 271.65], capability: lidar, duration: 22.0}
  - {name: task_108, position: [949.44, 794.86], capability: gripper, duration: 32.0}
  - {name: task_109, position: [974.86, 704.93], capability: camera, duration: 37.0}
  - {name: task_110, position: [577.3, 109.76], capability: gripper, duration: 39.0}
  - {name: task_111, position: [64.77, 430.5], capability: sonar, duration: 32.0}
  - {name: task_112, position: [654.3, 816.18], capability: lidar, duration: 10.0}
  - {name: task_113, position: [760.26, 794.21], capability: sonar, duration: 55.0}
  - {name: task_114, position: [875.84, 838.62], capability: sonar, duration: 55.0}
  - {name: task_115, position: [121.31, 886.5], capability: camera, duration: 30.0}
  - {name: task_116, position: [575.55, 70.38], capability: lidar, duration: 18.0}
  - {name: task_117, position: [763.27, 561.4], capability: camera, duration: 57.0}
  - {name: task_118, position: [732.56, 308.1], capability: gripper, duration: 28.0}
  - {name: task_119, position: [967.05, 645.57], capability: gripper, duration: 31.0}
  - {name: task_120, position: [852.2, 954.73], capability: lidar, duration: 32.0}
  - {name: task_121, position: [376.02, 809.29], capability: lidar, duration: 14.0}
  - {name: task_122, position: [526.86, 21.77], capability: lidar, duration: 16.0}
  - {name: task_123, position: [856.02, 1.52], capability: gripper, duration: 25.0}
  - {name: task_124, position: [13.38, 828.21], capability: gripper, duration: 47.0}
  - {name: task_125, position: [426.77, 98.8], capability: gripper, duration: 57.0}
  - {name: task_126, position: [228.31, 215.48], capability: camera, duration: 16.0}
  - {name: task_127, position: [569.57, 236.14], capability: camera, duration: 31.0}
  - {name: task_128, position: [229.55, 80.15], capability: lidar, duration: 46.0}
  - {name: task_129, position: [769.38, 261.64], capability: sonar, duration: 29.0}
  - {name: task_130, position: [388.75, 571.61], capability: camera, duration: 50.0}
  - {name: task_131, position: [278.03, 930.73], capability: gripper, duration: 32.0}
  - {name: task_132, position: [361.39, 658.22], capability: sonar, duration: 49.0}
  - {name: task_133, position: [808.62, 15.91], capability: gripper, duration: 58.0}
  - {name: task_134, position: [580.05, 890.62], capability: camera, duration: 22.0}
  - {name: task_135, position: [599.62, 398.97], capability: lidar, duration: 50.0}
  - {name: task_136, position: [335.37, 133.6], capability: camera, duration: 6.0}
  - {name: task_137, position: [554.18, 588.57], capability: gripper, duration: 36.0}
  - {name: task_138, position: [625.35, 482.43], capability: sonar, duration: 49.0}
  - {name: task_139, position: [415.31, 614.33], capability: gripper, duration: 7.0}
  - {name: task_140, position: [882.77, 689.93], capability: gripper, duration: 51.0}
  - {name: task_141, position: [511.3, 425.59], capability: sonar, duration: 21.0}
  - {name: task_142, position: [789.89, 843.31], capability: gripper, duration: 31.0}
  - {name: task_143, position: [367.26, 943.06], capability: sonar, duration: 6.0}
  - {name: task_144, position: [770.13, 600.82], capability: camera, duration: 20.0}
  - {name: task_145, position: [455.08, 663.26], capability: lidar, duration: 12.0}
  - {name: task_146, position: [199.27, 142.72], capability: gripper, duration: 43.0}
  - {name: task_147, position: [249.4, 370.34], capability: lidar, duration: 6.0}
  - {name: task_148, position: [970.69, 100.54], capability: lidar, duration: 37.0}
  - {name: task_149, position: [204.53, 623.7], capability: lidar, duration: 42.0}
