mission:
  name: problem_309
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [531.98, 648.5]
    capabilities: [camera, gripper, lidar]
  - name: agent_1
    position: [164.41, 792.49]
    capabilities: [sonar]
  - name: agent_2
    position: [200.37, 386.96]
    capabilities: [camera, gripper]
  - name: agent_3
    position: [775.93, 210.96]
    capabilities: [gripper, sonar, lidar]
  - name: agent_4
    position: [23.02, 7.19]
    capabilities: [camera, sonar]
  - name: agent_5
    position: [474.95, 705.59]
    capabilities: [lidar]
  - name: agent_6
    position: [69.69, 740.5]
    capabilities: [gripper, lidar]
  - name: agent_7
    position: [168.31, 655.43]
    capabilities: [camera, sonar]
  - name: agent_8
    position: [912.85, 949.24]
    capabilities: [camera, gripper]
  - name: agent_9
    position: [507.66, 79.88]
    capabilities: [camera]
tasks:
  - {name: task_0, position: [980.66, 930.67], capability: lidar, duration: 26.0}
  - {name: task_1, position: [350.94, 333.62], capability: gripper, duration: 8.0}
  - {name: task_2, position: [73.05, 857.67], capability: lidar, duration: 13.0}
  - {name: task_3, position: [552.59, 889.24], capability: gripper, duration: 11.0}
  - {name: task_4, position: [526.88, 526.47], capability: sonar, duration: 26.0}
  - {name: task_5, position: [482.99, 468.98], capability: lidar, duration: 42.0}
  - {name: task_6, position: [616.17, 1.02], capability: sonar, duration: 23.0}
  - {name: task_7, position: [144.34, 472.02], capability: lidar, duration: 11.0}
  - {name: task_8, position: [445.84, 908.74], capability: camera, duration: 8.0}
  - {name: task_9, position: [960.32, 536.83], capability: sonar, duration: 11.0}
  - {name: task_10, position: [462.69, 20.35], capability: gripper, duration: 31.0}
  - {name: task_11, position: [693.93, 548.15], capability: gripper, duration: 6.0}
  - {name: task_12, position: [693.42, 915.01], capability: gripper, duration: 39.0}
  - {name: task_13, position: [972.67, 295.54], capability: camera, duration: 54.0}
  - {name: task_14, position: [285.62, 822.63], capability: gripper, duration: 16.0}
  - {name: task_15, position: [392.7, 879.03], capability: gripper, duration: 40.0}
  - {name: task_16, position: [879.24, 765.39], capability: sonar, duration: 17.0}
  - {name: task_17, position: [248.3, 404.34], capability: camera, duration: 39.0}
  - {name: task_18, position: [986.0, 814.8], capability: gripper, duration: 25.0}
  - {name: task_19, position: [281.17, 124.46], capability: camera, duration: 49.0}
  - {name: task_20, position: [718.9, 952.0], capability: sonar, duration: 22.0}
  - {name: task_21, position: [921.18, 810.23], capability: lidar, duration: 30.0}
  - {name: task_22, position: [285.24, 299.97], capability: camera, duration: 15.0}
  - {name: task_23, position: [242.69, 390.85], capability: camera, duration: 36.0}
  - {name: task_24, position: [654.27, 387.85], capability: sonar, duration: 7.0}
  - {name: task_25, position: [174.85, 121.79], capability: sonar, duration: 46.0}
  - {name: task_26, position: [465.1, 21.51], capability: lidar, duration: 53.0}
  - {name: task_27, position: [780.69, 38.02], capability: gripper, duration: 33.0}
  - {name: task_28, position: [314.36, 214.9], capability: gripper, duration: 55.0}
  - {name: task_29, position: [150.89, 198.56], capability: lidar, duration: 38.0}
  - {name: task_30, position: [907.44, 939.87], capability: sonar, duration: 35.0}
  - {name: task_31, position: [763.24, 533.61], capability: lidar, duration: 17.0}
  - {name: task_32, position: [257.5, 282.15], capability: sonar, duration: 29.0}
  - {name: task_33, position: [995.94, 658.94], capability: lidar, duration: 9.0}
  - {name: task_34, position: [813.47, 226.15], capability: sonar, duration: 26.0}
  - {name: task_35, position: [527.72, 387.63], capability: sonar, duration: 20.0}
  - {name: task_36, position: [257.16, 915.4], capability: sonar, duration: 46.0}
  - {name: task_37, position: [704.48, 935.75], capability: lidar, duration: 11.0}
  - {name: task_38, position: [104.46, 402.16], capability: gripper, duration: 15.0}
  - {name: task_39, position: [132.38, 954.45], capability: lidar, duration: 24.0}
  - {name: task_40, position: [978.26, 966.56], capability: lidar, duration: 28.0}
  - {name: task_41, position: [867.79, 899.34], capability: lidar, duration: 42.0}
  - {name: task_42, position: [79.3, 394.3], capability: camera, duration: 59.0}
  - {name: task_43, position: [904.92, 430.55], capability: gripper, duration: 59.0}
  - {name: task_44, position: [601.54, 232.15], capability: gripper, duration: 9.0}
  - {name: task_45, position: [704.24, 283.5], capability: lidar, duration: 41.0}
  - {name: task_46, position: [99.02, 2.37], capability: camera, duration: 39.0}
  - {name: task_47, position: [142.34, 419.07], capability: lidar, duration: 52.0}
  - {name: task_48, position: [126.86, 686.57], capability: camera, duration: 10.0}
  - {name: task_49, position: [282.98, 133.69], capability: camera, duration: 19.0}
  - {name: task_50, position: [226.49, 27.86], capability: gripper, duration: 49.0}
  - {name: task_51, position: [831.89, 707.93], capability: sonar, duration: 14.0}
  - {name: task_52, position: [566.85, 557.53], capability: camera, duration: 47.0}
  - {name: task_53, position: [5.14, 585.11], capability: gripper, duration: 40.0}
  - {name: task_54, position: [405.25, 589.14], capability: gripper, duration: 11.0}
  - {name: task_55, position: [815.09, 422.28], capability: lidar, duration: 23.0}
  - {name: task_56, position: [157.72, 151.52], capability: sonar, duration: 45.0}
  - {name: task_57, position: [167.52, 658.62], capability: lidar, duration: 35.0}
  - {name: task_58, position: [126.5, 197.44], capability: lidar, duration: 51.0}
  - {name: task_59, position: [626.52, 941.75], capability: gripper, duration: 14.0}
  - {name: task_60, position: [133.71, 333.33], capability: sonar, duration: 54.0}
  - {name: task_61, position: [692.77, 9.55], capability: lidar, duration: 9.0}
  - {name: task_62, position: [558.2, 955.0], capability: lidar, duration: 16.0}
  - {name: task_63, position: [846.86, 28.96], capability: sonar, duration: 40.0}
  - {name: task_64, position: [110.6, 213.23], capability: gripper, duration: 11.0}
  - {name: task_65, position: [386.95, 84.91], capability: gripper, duration: 19.0}
  - {name: task_66, position: [535.03, 276.52], capability: gripper, duration: 14.0}
  - {name: task_67, position: [297.64, 880.93], capability: lidar, duration: 55.0}
  - {name: task_68, position: [547.69, 687.69], capability: lidar, duration: 27.0}
  - {name: task_69, position: [268.67, 372.37], capability: lidar, duration: 42.0}
  - {name: task_70, position: [254.01, 621.04], capability: gripper, duration: 29.0}
  - {name: task_71, position: [262.32, 149.85], capability: sonar, duration: 29.0}
  - {name: task_72, position: [642.05, 917.89], capability: camera, duration: 43.0}
  - {name: task_73, position: [349.32, 777.56], capability: lidar, duration: 49.0}
  - {name: task_74, position: [958.29, 864.5], capability: sonar, duration: 6.0}
  - {name: task_75, position: [878.92, 120.88], capability: gripper, duration: 12.0}
  - {name: task_76, position: [338.49, 392.52], capability: sonar, duration: 35.0}
  - {name: task_77, position: [759.81, 737.04], capability: sonar, duration: 30.0}
  - {name: task_78, position: [121.29, 258.35], capability: camera, duration: 11.0}
  - {name: task_79, position: [782.63, 453.87], capability: lidar, duration: 49.0}
  - {name: task_80, position: [40.92, 157.99], capability: camera, duration: 32.0}
  - {name: task_81, position: [515.4, 99.9], capability: gripper, duration: 33.0}
  - {name: task_82, position: [897.89, 29.38], capability: sonar, duration: 46.0}
  - {name: task_83, position: [199.1, 572.5], capability: gripper, duration: 12.0}
  - {name: task_84, position: [418.78, 943.28], capability: lidar, duration: 19.0}
  - {name: task_85, position: [289.38, 502.21], capability: lidar, duration: 12.0}
  - {name: task_86, position: [353.73, 835.78], capability: gripper, duration: 38.0}
  - {name: task_87, position: [760.4, 288.21], capability: gripper, duration: 23.0}
  - {name: task_88, position: [94.47, 140.27], capability: camera, duration: 45.0}
  - {name: task_89, position: [376.29, 297.41], capability: lidar, duration: 6.0}
  - {name: task_90, position: [68.58, 736.42], capability: gripper, duration: 47.0}
  - {name: task_91, position: [669.9, 50.25], capability: gripper, duration: 53.0}
  - {name: task_92, position: [375.16, 642.21], capability: sonar, duration: 25.0}
  - {name: task_93, position: [918.47, 155.9], capability: gripper, duration: 54.0}
  - {name: task_94, position: [105.21, 947.97], capability: lidar, duration: 14.0}
  - {name: task_95, position: [598.59, 128.57], capability: sonar, duration: 49.0}
  - {name: task_96, position: [598.57, 125.88], capability: lidar, duration: 57.0}
  - {name: task_97, position: [838.96, 689.51], capability: lidar, duration: 38.0}
  - {name: task_98, position: [993.43, 509.15], capability: sonar, duration: 55.0}
  - {name: task_99, position: [263.47, 856.36], capability: lidar, duration: 48.0}
  - {name: task_100, position: [408.4, 487.7], capability: sonar, duration: 26.0}
  - {name: task_101, position: [481.03, 65.06], capability: gripper, duration: 27.0}
  - {name: task_102, position: [744.21, 885.56], capability: lidar, duration: 21.0}
  - {name: task_103, position: [76.76, 279.14], capability: camera, duration: 6.0}
  - {name: task_104, position: [110.28, 111.17], capability: sonar, duration: 18.0}
  - {name: task_105, position: [790.95, 404.87], capability: sonar, duration: 15.0}
  - {name: task_106, position: [564.83, 958.97], capability: gripper, duration: 43.0}
  - {name: task_107, position: [490.73, 973.85], capability: gripper, duration: 21.0}
  - {name: task_108, position: [544.18, 540.7], capability: sonar, duration: 56.0}
  - {name: task_109, position: [707.17, 636.46], capability: camera, duration: 18.0}
  - {name: task_110, position: [913.83, 409.35], capability: sonar, duration: 37.0}
  - {name: task_111, position: [627.98, 180.79], capability: camera, duration: 47.0}
  - {name: task_112, position: [898.1, 1.54], capability: gripper, duration: 49.0}
  - {name: task_113, position: [82.44, 726.91], capability: lidar, duration: 28.0}
  - {name: task_114, position: [345.99, 404.3], capability: camera, duration: 33.0}
  - {name: task_115, position: [506.14, 746.9], capability: lidar, duration: 49.0}
  - {name: task_116, position: [444.55, 241.37], capability: gripper, duration: 50.0}
  - {name: task_117, position: [701.78, 891.91], capability: gripper, duration: 42.0}
  - {name: task_118, position: [850.75, 62.19], capability: sonar, duration: 25.0}
  - {name: task_119, position: [495.53, 606.62], capability: gripper, duration: 24.0}
  - {name: task_120, position: [69.46, 694.76], capability: camera, duration: 48.0}
  - {name: task_121, position: [769.73, 380.47], capability: camera, duration: 36.0}
  - {name: task_122, position: [529.17, 186.28], capability: sonar, duration: 41.0}
  - {name: task_123, position: [342.63, 603.74], capability: sonar, duration: 26.0}
  - {name: task_124, position: [162.4, 718.32], capability: gripper, duration: 15.0}
  - {name: task_125, position: [976.47, 215.14], capability: gripper, duration: 20.0}
  - {name: task_126, position: [317.1, 423.01], capability: camera, duration: 34.0}
  - {name: task_127, position: [440.05, 732.74], capability: camera, duration: 37.0}
  - {name: task_128, position: [425.97, 152.05], capability: camera, duration: 46.0}
  - {name: task_129, position: [431.37, 669.94], capability: lidar, duration: 28.0}
  - {name: task_130, position: [409.4, 127.5], capability: camera, duration: 27.0}
  - {name: task_131, position: [426.17, 119.28], capability: sonar, duration: 13.0}
  - {name: task_132, position: [573.88, 643.11], capability: camera, duration: 39.0}
  - {name: task_133, position: [918.24, 921.35], capability: camera, duration: 45.0}
  - {name: task_134, position: [65.05, 155.26], capability: sonar, duration: 15.0}
  - {name: task_135, position: [898.14, 644.38], capability: lidar, duration: 20.0}
  - {name: task_136, position: [36.56, 794.23], capability: camera, duration: 19.0}
  - {name: task_137, position: [689.61, 385.66], capability: lidar, duration: 24.0}
  - {name: task_138, position: [70.78, 853.65], capability: lidar, duration: 39.0}
  - {name: task_139, position: [153.95, 758.22], capability: camera, duration: 23.0}
  - {name: task_140, position: [485.59, 727.15], capability: lidar, duration: 44.0}
  - {name: task_141, position: [332.44, 926.15], capability: lidar, duration: 23.0}
  - {name: task_142, position: [868.48, 89.73], capability: gripper, duration: 15.0}
  - {name: task_143, position: [138.13, 31.31], capability: gripper, duration: 41.0}
  - {name: task_144, position: [149.05, 998.22], capability: sonar, duration: 13.0}
  - {name: task_145, position: [991.94, 508.56], capability: camera, duration: 60.0}
  - {name: task_146, position: [78.73, 662.87], capability: sonar, duration: 40.0}
  - {name: task_147, position: [54.79, 156.53], capability: camera, duration: 7.0}
  - {name: task_148, position: [539.65, 352.41], capability: gripper, duration: 6.0}
  - {name: task_149, position: [490.02, 33.0], capability: gripper, duration: 10.0}
