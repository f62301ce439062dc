mission:
  name: problem_306
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [833.04, 927.55]
    capabilities: [camera, sonar]
  - name: agent_1
    position: [720.57, 78.7]
    capabilities: [camera]
  - name: agent_2
    position: [545.12, 433.83]
    capabilities: [camera, sonar]
  - name: agent_3
    position: [938.23, 143.84]
    capabilities: [camera, sonar]
  - name: agent_4
    position: [917.99, 935.64]
    capabilities: [gripper, sonar, lidar]
  - name: agent_5
    position: [604.9, 421.56]
    capabilities: [gripper, lidar]
  - name: agent_6
    position: [650.53, 231.14]
    capabilities: [camera, gripper, sonar]
  - name: agent_7
    position: [445.76, 752.67]
    capabilities: [camera, gripper]
  - name: agent_8
    position: [419.32, 931.99]
    capabilities: [gripper, sonar, lidar]
  - name: agent_9
    position: [476.24, 71.65]
    capabilities: [sonar, lidar]
tasks:
  - {name: task_0, position: [156.09, 140.23], capability: gripper, duration: 41.0}
  - {name: task_1, position: [538.54, 250.41], capability: camera, duration: 53.0}
  - {name: task_2, position: [770.95, 299.55], capability: sonar, duration: 19.0}
  - {name: task_3, position: [96.8, 805.62], capability: lidar, duration: 5.0}
  - {name: task_4, position: [225.25, 134.14], capability: gripper, duration: 30.0}
  - {name: task_5, position: [854.86, 140.03], capability: camera, duration: 36.0}
  - {name: task_6, position: [841.19, 17.06], capability: lidar, duration: 23.0}
  - {name: task_7, position: [254.77, 133.8], capability: sonar, duration: 42.0}
  - {name: task_8, position: [230.18, 786.79], capability: gripper, duration: 54.0}
  - {name: task_9, position: [131.67, 574.43], capability: camera, duration: 43.0}
  - {name: task_10, position: [848.34, 939.04], capability: lidar, duration: 12.0}
  - {name: task_11, position: [451.85, 856.93], capability: gripper, duration: 9.0}
  - {name: task_12, position: [2.09, 984.42], capability: sonar, duration: 60.0}
  - {name: task_13, position: [5.76, 527.36], capability: sonar, duration: 56.0}
  - {name: task_14, position: [499.61, 436.55], capability: lidar, duration: 58.0}
  - {name: task_15, position: [67.46, 468.37], capability: sonar, duration: 27.0}
  - {name: task_16, position: [286.4, 799.23], capability: camera, duration: 12.0}
  - {name: task_17, position: [729.28, 308.57], capability: camera, duration: 36.0}
  - {name: task_18, position: [263.69, 295.4], capability: gripper, duration: 42.0}
  - {name: task_19, position: [215.61, 525.45], capability: sonar, duration: 20.0}
  - {name: task_20, position: [747.06, 995.75], capability: camera, duration: 33.0}
  - {name: task_21, position: [531.0, 306.2], capability: camera, duration: 47.0}
  - {name: task_22, position: [672.03, 677.95], capability: sonar, duration: 42.0}
  - {name: task_23, position: [876.57, 372.22], capability: lidar, duration: 55.0}
  - {name: task_24, position: [50.48, 516.64], capability: camera, duration: 38.0}
  - {name: task_25, position: [374.13, 151.05], capability: camera, duration: 12.0}
  - {name: task_26, position: [253.32, 668.47], capability: sonar, duration: 16.0}
  - {name: task_27, position: [30.41, 933.83], capability: gripper, duration: 52.0}
  - {name: task_28, position: [503.64, 192.6], capability: sonar, duration: 7.0}
  - {name: task_29, position: [746.92, 809.65], capability: lidar, duration: 12.0}
  - {name: task_30, position: [919.39, 376.6], capability: lidar, duration: 32.0}
  - {name: task_31, position: [229.63, 963.75], capability: gripper, duration: 12.0}
  - {name: task_32, position: [755.84, 582.26], capability: sonar, duration: 59.0}
  - {name: task_33, position: [711.03, 484.99], capability: camera, duration: 34.0}
  - {name: task_34, position: [939.9, 500.32], capability: gripper, duration: 34.0}
  - {name: task_35, position: [920.52, 28.48], capability: camera, duration: 40.0}
  - {name: task_36, position: [925.15, 817.27], capability: lidar, duration: 21.0}
  - {name: task_37, position: [246.81, 11.2], capability: sonar, duration: 8.0}
  - {name: task_38, position: [427.87, 818.34], capability: sonar, duration: 42.0}
  - {name: task_39, position: [446.8, 731.05], capability: sonar, duration: 17.0}
  - {name: task_40, position: [457.53, 123.58], capability: camera, duration: 30.0}
  - {name: task_41, position: [182.98, 459.9], capability: gripper, duration: 35.0}
  - {name: task_42, position: [827.66, 363.41], capability: lidar, duration: 12.0}
  - {name: task_43, position: [187.54, 163.34], capability: sonar, duration: 13.0}
  - {name: task_44, position: [220.21, 171.95], capability: sonar, duration: 49.0}
  - {name: task_45, position: [255.14, 493.23], capability: sonar, duration: 16.0}
  - {name: task_46, position: [374.22, 310.73], capability: camera, duration: 9.0}
  - {name: task_47, position: [300.51, 89.18], capability: gripper, duration: 38.0}
  - {name: task_48, position: [943.82, 807.89], capability: lidar, duration: 9.0}
  - {name: task_49, position: [534.81, 327.47], capability: gripper, duration: 44.0}
  - {name: task_50, position: [322.02, 387.15], capability: camera, duration: 43.0}
  - {name: task_51, position: [358.44, 31.4], capability: lidar, duration: 24.0}
  - {name: task_52, position: [764.76, 815.12], capability: sonar, duration: 55.0}
  - {name: task_53, position: [593.6, 671.46], capability: camera, duration: 21.0}
  - {name: task_54, position: [239.74, 750.2], capability: lidar, duration: 13.0}
  - {name: task_55, position: [221.83, 678.54], capability: gripper, duration: 24.0}
  - {name: task_56, position: [481.3, 690.2], capability: gripper, duration: 15.0}
  - {name: task_57, position: [479.53, 402.07], capability: camera, duration: 15.0}
  - {name: task_58, position: [332.5, 908.63], capability: camera, duration: 55.0}
  - {name: task_59, position: [664.94, 54.96], capability: sonar, duration: 11.0}
  - {name: task_60, position: [672.41, 955.26], capability: lidar, duration: 16.0}
  - {name: task_61, position: [297.79, 245.62], capability: gripper, duration: 44.0}
  - {name: task_62, position: [200.06, 445.4], capability: lidar, duration: 26.0}
  - {name: task_63, position: [240.65, 110.68], capability: camera, duration: 38.0}
  - {name: task_64, position: [168.06, 933.32], capability: lidar, duration: 14.0}
  - {name: task_65, position: [476.16, 855.27], capability: camera, duration: 19.0}
  - {name: task_66, position: [465.46, 634.72], capability: camera, duration: 50.0}
  - {name: task_67, position: [949.38, 626.37], capability: sonar, duration: 9.0}
  - {name: task_68, position: [121.48, 184.14], capability: sonar, duration: 52.0}
  - {name: task_69, position: [597.14, 135.39], capability: lidar, duration: 53.0}
  - {name: task_70, position: [258.41, 839.81], capability: sonar, duration: 33.0}
  - {name: task_71, position: [835.11, 808.13], capability: sonar, duration: 22.0}
  - {name: task_72, position: [82.56, 727.67], capability: lidar, duration: 39.0}
  - {name: task_73, position: [665.78, 66.81], capability: camera, duration: 48.0}
  - {name: task_74, position: [141.08, 142.57], capability: lidar, duration: 16.0}
  - {name: task_75, position: [976.79, 377.36], capability: lidar, duration: 27.0}
  - {name: task_76, position: [708.2, 259.55], capability: camera, duration: 53.0}
  - {name: task_77, position: [898.65, 195.65], capability: camera, duration: 43.0}
  - {name: task_78, position: [423.79, 165.22], capability: gripper, duration: 33.0}
  - {name: task_79, position: [210.89, 882.6], capability: gripper, duration: 10.0}
  - {name: task_80, position: [998.29, 861.83], capability: camera, duration: 48.0}
  - {name: task_81, position: [718.24, 424.21], capability: gripper, duration: 17.0}
  - {name: task_82, position: [796.97, 617.82], capability: camera, duration: 24.0}
  - {name: task_83, position: [359.94, 739.1], capability: lidar, duration: 34.0}
  - {name: task_84, position: [709.69, 768.78], capability: sonar, duration: 51.0}
  - {name: task_85, position: [613.92, 546.29], capability: camera, duration: 49.0}
  - {name: task_86, position: [153.66, 572.68], capability: sonar, duration: 46.0}
  - {name: task_87, position: [848.02, 928.52], capability: lidar, duration: 19.0}
  - {name: task_88, position: [626.15, 253.05], capability: lidar, duration: 21.0}
  - {name: task_89, position: [477.74, 733.11], capability: lidar, duration: 48.0}
  - {name: task_90, position: [764.52, 815.07], capability: camera, duration: 14.0}
  - {name: task_91, position: [618.07, 39.12], capability: sonar, duration: 16.0}
  - {name: task_92, position: [795.65, 993.23], capability: sonar, duration: 54.0}
  - {name: task_93, position: [974.15, 223.43], capability: lidar, duration: 50.0}
  - {name: task_94, position: [815.16, 320.06], capability: camera, duration: 17.0}
  - {name: task_95, position: [177.19, 282.97], capability: lidar, duration: 42.0}
  - {name: task_96, position: [205.2, 580.44], capability: camera, duration: 16.0}
  - {name: task_97, position: [221.3, 317.9], capability: gripper, duration: 8.0}
  - {name: task_98, position: [621.98, 816.69], capability: lidar, duration: 44.0}
  - {name: task_99, position: [563.48, 260.34], capability: lidar, duration: 47.0}
  - {name: task_100, position: [603.15, 559.7], capability: camera, duration: 44.0}
  - {name: task_101, position: [75.96, 948.66], capability: camera, duration: 49.0}
  - {name: task_102, position: [147.92, 310.76], capability: lidar, duration: 35.0}
  - {name: task_103, position: [894.44, 265.9], capability: camera, duration: 60.0}
  - {name: task_104, position: [179.76, 476.6], capability: gripper, duration: 58.0}
  - {name: task_105, position: [863.54, 257.98], capability: camera, duration: 9.0}
  - {name: task_106, position: [76.51, 622.48], capability: lidar, duration: 53.0}
  - {name: task_107, position: [626.1, 819.48], capability: gripper, duration: 16.0}
  - {name: task_108, position: [850.5, 26.77], capability: gripper, duration: 8.0}
  - {name: task_109, position: [393.96, 438.04], capability: lidar, duration: 26.0}
  - {name: task_110, position: [745.95, 7.57], capability: camera, duration: 48.0}
  - {name: task_111, position: [596.19, 916.66], capability: gripper, duration: 5.0}
  - {name: task_112, position: [534.99, 795.28], capability: lidar, duration: 41.0}
  - {name: task_113, position: [949.58, 996.81], capability: sonar, duration: 19.0}
  - {name: task_114, position: [217.93, 192.21], capability: lidar, duration: 18.0}
  - {name: task_115, position: [981.79, 39.28], capability: gripper, duration: 15.0}
  - {name: task_116, position: [430.87, 660.19], capability: sonar, duration: 48.0}
  - {name: task_117, position: [592.88, 688.97], capability: sonar, duration: 21.0}
  - {name: task_118, position: [766.67, 522.06], capability: lidar, duration: 46.0}
  - {name: task_119, position: [574.54, 734.71], capability: lidar, duration: 15.0}
  - {name: task_120, position: [78.32, 225.0], capability: lidar, duration: 12.0}
  - {name: task_121, position: [509.73, 936.56], capability: gripper, duration: 32.0}
  - {name: task_122, position: [525.48, 155.08], capability: camera, duration: 50.0}
  - {name: task_123, position: [391.29, 599.87], capability: sonar, duration: 43.0}
  - {name: task_124, position: [144.6, 298.63], capability: sonar, duration: 47.0}
  - {name: task_125, position: [258.47, 983.9], capability: camera, duration: 25.0}
  - {name: task_126, position: [286.84, 419.08], capability: camera, duration: 15.0}
  - {name: task_127, position: [965.88, 773.91], capability: gripper, duration: 26.0}
  - {name: task_128, position: [210.95, 605.66], capability: sonar, duration: 60.0}
  - {name: task_129, position: [358.42, 662.08], capability: gripper, duration: 57.0}
  - {name: task_130, position: [869.01, 417.39], capability: camera, duration: 44.0}
  - {name: task_131, position: [241.55, 739.74], capability: sonar, duration: 13.0}
  - {name: task_132, position: [153.66, 197.42], capability: camera, duration: 38.0}
  - {name: task_133, position: [86.46, 618.74], capability: sonar, duration: 26.0}
  - {name: task_134, position: [601.87, 822.5], capability: lidar, duration: 56.0}
  - {name: task_135, position: [604.8, 432.17], capability: camera, duration: 22.0}
  - {name: task_136, position: [509.43, 500.7], capability: gripper, duration: 19.0}
  - {name: task_137, position: [333.01, 324.0], capability: camera, duration: 26.0}
  - {name: task_138, position: [340.0, 403.56], capability: sonar, duration: 45.0}
  - {name: task_139, position: [308.14, 971.6], capability: gripper, duration: 53.0}
  - {name: task_140, position: [561.14, 365.58], capability: sonar, duration: 52.0}
  - {name: task_141, position: [628.68, 277.96], capability: gripper, duration: 20.0}
  - {name: task_142, position: [986.92, 730.27], capability: camera, duration: 46.0}
  - {name: task_143, position: [461.07, 269.48], capability: camera, duration: 6.0}
  - {name: task_144, position: [789.69, 28.98], capability: camera, duration: 18.0}
  - {name: task_145, position: [369.1, 640.53], capability: camera, duration: 53.0}
  - {name: task_146, position: [178.29, 189.64], capability: gripper, duration: 19.0}
  - {name: task_147, position: [838.57, 253.15], capability: gripper, duration: 43.0}
  - {name: task_148, position: [832.61, 396.04], capability: gripper, duration: 27.0}
  - {name: task_149, position: [789.53, 355.13], capability: gripper, duration: 38.0}
