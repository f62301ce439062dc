mission:
  name: problem_301
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [904.88, 676.54]
    capabilities: [camera, lidar]
  - name: agent_1
    position: [65.13, 680.91]
    capabilities: [gripper, sonar, lidar]
  - name: agent_2
    position: [878.06, 572.22]
    capabilities: [camera, sonar, lidar]
  - name: agent_3
    position: [310.25, 709.22]
    capabilities: [camera, sonar, lidar]
  - name: agent_4
    position: [147.63, 686.54]
    capabilities: [camera, gripper, lidar]
  - name: agent_5
    position: [699.04, 235.07]
    capabilities: [camera, sonar]
  - name: agent_6
    position: [778.53, 897.57]
    capabilities: [sonar, lidar]
  - name: agent_7
    position: [982.75, 232.56]
    capabilities: [camera, gripper]
  - name: agent_8
    position: [82.18, 28.43]
    capabilities: [sonar]
  - name: agent_9
    position: [706.25, 789.15]
    capabilities: [camera, gripper, lidar]
tasks:
  - {name: task_0, position: [576.29, 599.21], capability: sonar, duration: 15.0}
  - {name: task_1, position: [494.5, 850.94], capability: lidar, duration: 14.0}
  - {name: task_2, position: [743.9, 191.05], capability: sonar, duration: 15.0}
  - {name: task_3, position: [629.0, 215.19], capability: gripper, duration: 23.0}
  - {name: task_4, position: [530.58, 47.43], capability: lidar, duration: 35.0}
  - {name: task_5, position: [678.76, 761.16], capability: lidar, duration: 20.0}
  - {name: task_6, position: [754.23, 802.92], capability: lidar, duration: 23.0}
  - {name: task_7, position: [422.98, 767.7], capability: sonar, duration: 58.0}
  - {name: task_8, position: [50.92, 50.31], capability: lidar, duration: 23.0}
  - {name: task_9, position: [407.23, 175.8], capability: sonar, duration: 17.0}
  - {name: task_10, position: [147.37, 696.13], capability: lidar, duration: 8.0}
  - {name: task_11, position: [680.06, 50.6], capability: sonar, duration: 28.0}
  - {name: task_12, position: [700.19, 876.03], capability: gripper, duration: 22.0}
  - {name: task_13, position: [9.97, 538.39], capability: sonar, duration: 58.0}
  - {name: task_14, position: [834.97, 220.89], capability: camera, duration: 47.0}
  - {name: task_15, position: [855.24, 120.08], capability: sonar, duration: 24.0}
  - {name: task_16, position: [651.34, 581.82], capability: camera, duration: 33.0}
  - {name: task_17, position: [327.78, 144.96], capability: gripper, duration: 30.0}
  - {name: task_18, position: [510.96, 817.12], capability: sonar, duration: 20.0}
  - {name: task_19, position: [60.98, 615.37], capability: camera, duration: 35.0}
  - {name: task_20, position: [772.66, 395.28], capability: lidar, duration: 57.0}
  - {name: task_21, position: [473.99, 954.01], capability: sonar, duration: 9.0}
  - {name: task_22, position: [54.54, 280.43], capability: lidar, duration: 51.0}
  - {name: task_23, position: [936.59, 822.25], capability: lidar, duration: 40.0}
  - {name: task_24, position: [887.43, 465.11], capability: gripper, duration: 46.0}
  - {name: task_25, position: [398.64, 289.04], capability: camera, duration: 5.0}
  - {name: task_26, position: [774.97, 813.26], capability: camera, duration: 49.0}
  - {name: task_27, position: [826.94, 933.95], capability: sonar, duration: 19.0}
  - {name: task_28, position: [440.43, 196.29], capability: lidar, duration: 45.0}
  - {name: task_29, position: [525.17, 478.51], capability: camera, duration: 18.0}
  - {name: task_30, position: [51.47, 146.25], capability: camera, duration: 44.0}
  - {name: task_31, position: [432.2, 653.24], capability: sonar, duration: 38.0}
  - {name: task_32, position: [904.34, 953.56], capability: gripper, duration: 17.0}
  - {name: task_33, position: [609.28, 999.43], capability: sonar, duration: 55.0}
  - {name: task_34, position: [318.63, 796.5], capability: lidar, duration: 36.0}
  - {name: task_35, position: [5.73, 975.95], capability: sonar, duration: 33.0}
  - {name: task_36, position: [484.31, 320.84], capability: lidar, duration: 32.0}
  - {name: task_37, position: [699.06, 131.99], capability: gripper, duration: 32.0}
  - {name: task_38, position: [661.07, 759.3], capability: camera, duration: 34.0}
  - {name: task_39, position: [6.25, 820.04], capability: lidar, duration: 29.0}
  - {name: task_40, position: [742.46, 698.57], capability: gripper, duration: 24.0}
  - {name: task_41, position: [5.79, 17.94], capability: camera, duration: 21.0}
  - {name: task_42, position: [235.17, 281.76], capability: lidar, duration: 10.0}
  - {name: task_43, position: [819.22, 559.4], capability: camera, duration: 20.0}
  - {name: task_44, position: [727.62, 948.75], capability: sonar, duration: 19.0}
  - {name: task_45, position: [651.42, 583.72], capability: gripper, duration: 33.0}
  - {name: task_46, position: [872.41, 91.2], capability: lidar, duration: 19.0}
  - {name: task_47, position: [554.81, 865.61], capability: gripper, duration: 28.0}
  - {name: task_48, position: [979.53, 653.74], capability: sonar, duration: 9.0}
  - {name: task_49, position: [54.77, 419.27], capability: camera, duration: 45.0}
  - {name: task_50, position: [816.36, 886.9], capability: camera, duration: 34.0}
  - {name: task_51, position: [156.12, 254.32], capability: sonar, duration: 14.0}
  - {name: task_52, position: [915.74, 262.74], capability: lidar, duration: 31.0}
  - {name: task_53, position: [742.5, 861.38], capability: lidar, duration: 57.0}
  - {name: task_54, position: [925.28, 962.94], capability: gripper, duration: 50.0}
  - {name: task_55, position: [430.79, 184.22], capability: sonar, duration: 9.0}
  - {name: task_56, position: [982.55, 20.69], capability: gripper, duration: 39.0}
  - {name: task_57, position: [984.49, 981.33], capability: camera, duration: 47.0}
  - {name: task_58, position: [193.01, 805.46], capability: camera, duration: 19.0}
  - {name: task_59, position: [176.62, 149.76], capability: camera, duration: 56.0}
  - {name: task_60, position: [137.48, 388.13], capability: lidar, duration: 46.0}
  - {name: task_61, position: [875.41, 769.04], capability: lidar, duration: 20.0}
  - {name: task_62, position: [150.63, 351.19], capability: sonar, duration: 11.0}
  - {name: task_63, position: [377.61, 943.64], capability: gripper, duration: 17.0}
  - {name: task_64, position: [956.64, 566.21], capability: sonar, duration: 17.0}
  - {name: task_65, position: [451.27, 635.8], capability: lidar, duration: 50.0}
  - {name: task_66, position: [825.15, 813.78], capability: gripper, duration: 22.0}
  - {name: task_67, position: [423.28, 10.59], capability: lidar, duration: 35.0}
  - {name: task_68, position: [528.96, 178.77], capability: lidar, duration: 7.0}
  - {name: task_69, position: [37.66, 544.28], capability: gripper, duration: 35.0}
  - {name: task_70, position: [867.28, 395.1], capability: lidar, duration: 48.0}
  - {name: task_71, position: [427.06, 167.01], capability: camera, duration: 50.0}
  - {name: task_72, position: [656.26, 917.59], capability: gripper, duration: 56.0}
  - {name: task_73, position: [337.76, 252.35], capability: lidar, duration: 35.0}
  - {name: task_74, position: [534.92, 140.8], capability: sonar, duration: 58.0}
  - {name: task_75, position: [745.88, 895.96], capability: gripper, duration: 17.0}
  - {name: task_76, position: [625.28, 200.95], capability: gripper, duration: 36.0}
  - {name: task_77, position: [53.56, 972.53], capability: lidar, duration: 41.0}
  - {name: task_78, position: [776.53, 252.09], capability: camera, duration: 34.0}
  - {name: task_79, position: [22.51, 309.16], capability: lidar, duration: 9.0}
  - {name: task_80, position: [253.11, 612.64], capability: sonar, duration: 32.0}
  - {name: task_81, position: [906.47, 863.97], capability: gripper, duration: 20.0}
  - {name: task_82, position: [15.63, 229.27], capability: sonar, duration: 46.0}
  - {name: task_83, position: [246.42, 722.58], capability: lidar, duration: 12.0}
  - {name: task_84, position: [504.12, 372.96], capability: camera, duration: 6.0}
  - {name: task_85, position: [905.75, 200.97], capability: sonar, duration: 41.0}
  - {name: task_86, position: [131.07, 187.78], capability: gripper, duration: 48.0}
  - {name: task_87, position: [367.22, 309.8], capability: lidar, duration: 40.0}
  - {name: task_88, position: [399.8, 947.99], capability: camera, duration: 31.0}
  - {name: task_89, position: [650.11, 767.8], capability: gripper, duration: 20.0}
  - {name: task_90, position: [694.68, 42.37], capability: sonar, duration: 57.0}
  - {name: task_91, position: [976.68, 408.52], capability: sonar, duration: 57.0}
  - {name: task_92, position: [448.35, 699.41], capability: camera, duration: 7.0}
  - {name: task_93, position: [563.26, 611.29], capability: camera, duration: 23.0}
  - {name: task_94, position: [524.01, 733.84], capability: sonar, duration: 20.0}
  - {name: task_95, position: [324.13, 769.91], capability: gripper, duration: 31.0}
  - {name: task_96, position: [546.5, 955.68], capability: lidar, duration: 7.0}
  - {name: task_97, position: [468.31, 582.43], capability: sonar, duration: 18.0}
  - {name: task_98, position: [777.8, 497.05], capability: lidar, duration: 13.0}
  - {name: task_99, position: [251.57, 862.45], capability: gripper, duration: 10.0}
  - {name: task_100, position: [968.19, 864.11], capability: gripper, duration: 45.0}
  - {name: task_101, position: [107.68, 817.9], capability: sonar, duration: 57.0}
  - {name: task_102, position: [779.48, 31.69], capability: gripper, duration: 15.0}
  - {name: task_103, position: [47.59, 739.69], capability: camera, duration: 56.0}
  - {name: task_104, position: [159.12, 628.69], capability: lidar, duration: 14.0}
  - {name: task_105, position: [772.76, 504.26], capability: sonar, duration: 7.0}
  - {name: task_106, position: [915.25, 122.03], capability: lidar, duration: 14.0}
  - {name: task_107, position: [963.46, 671.36], capability: gripper, duration: 11.0}
  - {name: task_108, position: [186.9, 779.3], capability: lidar, duration: 21.0}
  - {name: task_109, position: [509.8, 401.99], capability: gripper, duration: 53.0}
  - {name: task_110, position: [377.96, 935.95], capability: lidar, duration: 11.0}
  - {name: task_111, position: [374.64, 265.46], capability: camera, duration: 10.0}
  - {name: task_112, position: [580.37, 360.81], capability: camera, duration: 38.0}
  - {name: task_113, position: [878.75, 85.29], capability: sonar, duration: 47.0}
  - {name: task_114, position: [492.2, 674.48], capability: lidar, duration: 36.0}
  - {name: task_115, position: [200.51, 965.18], capability: sonar, duration: 12.0}
  - {name: task_116, position: [495.62, 149.07], capability: gripper, duration: 28.0}
  - {name: task_117, position: [945.66, 927.84], capability: lidar, duration: 37.0}
  - {name: task_118, position: [864.58, 144.59], capability: camera, duration: 41.0}
  - {name: task_119, position: [57.6, 146.17], capability: gripper, duration: 49.0}
  - {name: task_120, position: [293.85, 935.18], capability: gripper, duration: 31.0}
  - {name: task_121, position: [965.26, 720.92], capability: sonar, duration: 16.0}
  - {name: task_122, position: [593.59, 580.95], capability: lidar, duration: 32.0}
  - {name: task_123, position: [733.65, 982.05], capability: lidar, duration: 49.0}
  - {name: task_124, position: [649.8, 763.64], capability: camera, duration: 18.0}
  - {name: task_125, position: [632.18, 826.14], capability: gripper, duration: 27.0}
  - {name: task_126, position: [431.33, 350.72], capability: sonar, duration: 19.0}
  - {name: task_127, position: [365.84, 514.39], capability: sonar, duration: 44.0}
  - {name: task_128, position: [628.74, 904.23], capability: sonar, duration: 50.0}
  - {name: task_129, position: [949.85, 62.98], capability: sonar, duration: 14.0}
  - {name: task_130, position: [88.91, 199.04], capability: sonar, duration: 55.0}
  - {name: task_131, position: [296.46, 623.09], capability: gripper, duration: 13.0}
  - {name: task_132, position: [899.8, 349.54], capability: camera, duration: 26.0}
  - {name: task_133, position: [978.38, 456.55], capability: gripper, duration: 51.0}
  - {name: task_134, position: [574.66, 496.97], capability: camera, duration: 53.0}
  - {name: task_135, position: [955.88, 701.99], capability: sonar, duration: 44.0}
  - {name: task_136, position: [302.03, 504.01], capability: lidar, duration: 46.0}
  - {name: task_137, position: [561.57, 59.0], capability: camera, duration: 58.0}
  - {name: task_138, position: [190.71, 808.65], capability: camera, duration: 56.0}
  - {name: task_139, position: [424.61, 517.68], capability: lidar, duration: 35.0}
  - {name: task_140, position: [243.39, 38.88], capability: sonar, duration: 25.0}
  - {name: task_141, position: [159.43, 34.38], capability: lidar, duration: 23.0}
  - {name: task_142, position: [888.47, 170.5], capability: lidar, duration: 31.0}
  - {name: task_143, position: [513.59, 911.8], capability: lidar, duration: 49.0}
  - {name: task_144, position: [217.65, 695.71], capability: camera, duration: 32.0}
  - {name: task_145, position: [580.86, 193.1], capability: camera, duration: 5.0}
  - {name: task_146, position: [904.45, 508.31], capability: lidar, duration: 32.0}
  - {name: task_147, position: [103.82, 563.8], capability: camera, duration: 53.0}
  - {name: task_148, position: [99.07, 931.43], capability: camera, duration: 26.0}
  - {name: task_149, position: [30.88, 508.38], capability: lidar, duration: 48.0}
