mission:
  name: problem_307
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [622.79, 210.93]
    capabilities: [camera, gripper, sonar]
  - name: agent_1
    position: [894.27, 65.83]
    capabilities: [gripper, sonar, lidar]
  - name: agent_2
    position: [399.24, 991.08]
    capabilities: [camera]
  - name: agent_3
    position: [104.6, 963.08]
    capabilities: [camera, sonar, lidar]
  - name: agent_4
    position: [730.28, 23.33]
    capabilities: [camera]
  - name: agent_5
    position: [181.66, 405.58]
    capabilities: [camera, gripper, lidar]
  - name: agent_6
    position: [946.04, 801.28]
    capabilities: [sonar, lidar]
  - name: agent_7
    position: [872.17, 445.12]
    capabilities: [camera, sonar]
  - name: agent_8
    position: [117.81, 203.68]
    capabilities: [gripper, sonar]
  - name: agent_9
    position: [969.2, 675.72]
    capabilities: [camera, sonar, lidar]
tasks:
  - {name: task_0, position: [877.98, 18.06], capability: camera, duration: 50.0}
  - {name: task_1, position: [813.96, 550.15], capability: camera, duration: 57.0}
  - {name: task_2, position: [321.76, 53.34], capability: lidar, duration: 24.0}
  - {name: task_3, position: [147.78, 646.35], capability: lidar, duration: 6.0}
  - {name: task_4, position: [596.12, 597.8], capability: sonar, duration: 52.0}
  - {name: task_5, position: [545.97, 406.34], capability: gripper, duration: 33.0}
  - {name: task_6, position: [568.12, 193.59], capability: sonar, duration: 46.0}
  - {name: task_7, position: [949.34, 275.87], capability: sonar, duration: 13.0}
  - {name: task_8, position: [960.74, 22.29], capability: sonar, duration: 35.0}
  - {name: task_9, position: [797.41, 215.7], capability: camera, duration: 52.0}
  - {name: task_10, position: [208.22, 126.03], capability: gripper, duration: 32.0}
  - {name: task_11, position: [239.91, 443.92], capability: lidar, duration: 31.0}
  - {name: task_12, position: [825.66, 492.73], capability: lidar, duration: 17.0}
  - {name: task_13, position: [409.46, 812.47], capability: camera, duration: 19.0}
  - {name: task_14, position: [958.46, 555.37], capability: lidar, duration: 54.0}
  - {name: task_15, position: [922.23, 368.59], capability: sonar, duration: 9.0}
  - {name: task_16, position: [635.85, 725.47], capability: gripper, duration: 57.0}
  - {name: task_17, position: [986.62, 222.44], capability: camera, duration: 29.0}
  - {name: task_18, position: [68.56, 207.23], capability: sonar, duration: 47.0}
  - {name: task_19, position: [968.23, 20.13], capability: lidar, duration: 30.0}
  - {name: task_20, position: [882.83, 864.68], capability: camera, duration: 52.0}
  - {name: task_21, position: [432.52, 611.87], capability: lidar, duration: 7.0}
  - {name: task_22, position: [587.02, 822.24], capability: camera, duration: 60.0}
  - {name: task_23, position: [750.97, 706.47], capability: camera, duration: 23.0}
  - {name: task_24, position: [213.41, 2.24], capability: gripper, duration: 44.0}
  - {name: task_25, position: [889.52, 792.38], capability: lidar, duration: 31.0}
  - {name: task_26, position: [72.44, 230.83], capability: lidar, duration: 13.0}
  - {name: task_27, position: [8.88, 704.6], capability: gripper, duration: 16.0}
  - {name: task_28, position: [261.26, 84.08], capability: lidar, duration: 30.0}
  - {name: task_29, position: [376.28, 167.71], capability: lidar, duration: 16.0}
  - {name: task_30, position: [704.04, 757.6], capability: gripper, duration: 29.0}
  - {name: task_31, position: [430.0, 230.77], capability: gripper, duration: 24.0}
  - {name: task_32, position: [531.3, 610.1], capability: lidar, duration: 15.0}
  - {name: task_33, position: [43.03, 838.0], capability: lidar, duration: 34.0}
  - {name: task_34, position: [920.48, 148.32], capability: gripper, duration: 55.0}
  - {name: task_35, position: [856.38, 632.86], capability: camera, duration: 18.0}
  - {name: task_36, position: [293.49, 765.02], capability: sonar, duration: 12.0}
  - {name: task_37, position: [620.99, 634.2], capability: camera, duration: 58.0}
  - {name: task_38, position: [689.6, 506.1], capability: sonar, duration: 13.0}
  - {name: task_39, position: [528.79, 597.12], capability: gripper, duration: 42.0}
  - {name: task_40, position: [417.2, 441.35], capability: gripper, duration: 50.0}
  - {name: task_41, position: [967.54, 445.69], capability: gripper, duration: 31.0}
  - {name: task_42, position: [309.29, 649.14], capability: lidar, duration: 21.0}
  - {name: task_43, position: [310.18, 299.21], capability: gripper, duration: 50.0}
  - {name: task_44, position: [97.29, 841.01], capability: gripper, duration: 23.0}
  - {name: task_45, position: [60.63, 446.71], capability: gripper, duration: 36.0}
  - {name: task_46, position: [440.65, 578.61], capability: camera, duration: 17.0}
  - {name: task_47, position: [686.09, 903.51], capability: lidar, duration: 46.0}
  - {name: task_48, position: [13.73, 479.05], capability: gripper, duration: 39.0}
  - {name: task_49, position: [598.47, 873.66], capability: camera, duration: 43.0}
  - {name: task_50, position: [323.84, 451.21], capability: lidar, duration: 37.0}
  - {name: task_51, position: [252.8, 652.03], capability: lidar, duration: 55.0}
  - {name: task_52, position: [71.23, 251.94], capability: lidar, duration: 58.0}
  - {name: task_53, position: [335.94, 212.41], capability: lidar, duration: 13.0}
  - {name: task_54, position: [545.42, 74.27], capability: gripper, duration: 57.0}
  - {name: task_55, position: [63.02, 147.41], capability: gripper, duration: 46.0}
  - {name: task_56, position: [589.12, 876.57], capability: camera, duration: 12.0}
  - {name: task_57, position: [468.18, 70.58], capability: sonar, duration: 51.0}
  - {name: task_58, position: [378.54, 109.78], capability: sonar, duration: 36.0}
  - {name: task_59, position: [152.94, 445.4], capability: lidar, duration: 51.0}
  - {name: task_60, position: [378.56, 555.75], capability: sonar, duration: 44.0}
  - {name: task_61, position: [15.4, 745.9], capability: lidar, duration: 5.0}
  - {name: task_62, position: [617.64, 646.22], capability: lidar, duration: 13.0}
  - {name: task_63, position: [196.56, 871.9], capability: sonar, duration: 42.0}
  - {name: task_64, position: [299.57, 907.0], capability: sonar, duration: 52.0}
  - {name: task_65, position: [835.92, 799.18], capability: sonar, duration: 45.0}
  - {name: task_66, position: [894.71, 369.13], capability: sonar, duration: 28.0}
  - {name: task_67, position: [786.76, 367.9], capability: lidar, duration: 40.0}
  - {name: task_68, position: [193.53, 417.92], capability: gripper, duration: 7.0}
  - {name: task_69, position: [539.12, 387.79], capability: gripper, duration: 45.0}
  - {name: task_70, position: [593.51, 287.43], capability: gripper, duration: 20.0}
  - {name: task_71, position: [591.96, 527.51], capability: sonar, duration: 50.0}
  - {name: task_72, position: [441.65, 906.22], capability: lidar, duration: 37.0}
  - {name: task_73, position: [691.87, 574.57], capability: camera, duration: 47.0}
  - {name: task_74, position: [719.87, 961.58], capability: sonar, duration: 17.0}
  - {name: task_75, position: [883.69, 858.77], capability: gripper, duration: 43.0}
  - {name: task_76, position: [925.77, 691.76], capability: gripper, duration: 38.0}
  - {name: task_77, position: [401.86, 306.37], capability: camera, duration: 19.0}
  - {name: task_78, position: [823.41, 923.41], capability: lidar, duration: 10.0}
  - {name: task_79, position: [39.81, 832.43], capability: camera, duration: 36.0}
  - {name: task_80, position: [985.32, 378.79], capability: sonar, duration: 38.0}
  - {name: task_81, position: [325.26, 255.81], capability: gripper, duration: 45.0}
  - {name: task_82, position: [822.26, 915.29], capability: gripper, duration: 36.0}
  - {name: task_83, position: [786.01, 363.01], capability: gripper, duration: 27.0}
  - {name: task_84, position: [975.09, 356.38], capability: lidar, duration: 30.0}
  - {name: task_85, position: [586.46, 696.71], capability: lidar, duration: 59.0}
  - {name: task_86, position: [818.71, 830.5], capability: camera, duration: 36.0}
  - {name: task_87, position: [460.22, 793.24], capability: gripper, duration: 21.0}
  - {name: task_88, position: [219.03, 228.47], capability: camera, duration: 23.0}
  - {name: task_89, position: [98.92, 679.27], capability: gripper, duration: 25.0}
  - {name: task_90, position: [360.34, 680.04], capability: lidar, duration: 15.0}
  - {name: task_91, position: [43.43, 215.76], capability: gripper, duration: 50.0}
  - {name: task_92, position: [967.97, 2.72], capability: sonar, duration: 6.0}
  - {name: task_93, position: [365.31, 9.66], capability: gripper, duration: 14.0}
  - {name: task_94, position: [726.57, 695.46], capability: sonar, duration: 27.0}
  - {name: task_95, position: [392.6, 229.17], capability: sonar, duration: 26.0}
  - {name: task_96, position: [841.87, 576.45], capability: lidar, duration: 17.0}
  - {name: task_97, position: [400.32, 838.18], capability: sonar, duration: 23.0}
  - {name: task_98, position: [354.3, 753.57], capability: camera, duration: 17.0}
  - {name: task_99, position: [28.5, 592.66], capability: sonar, duration: 28.0}
  - {name: task_100, position: [566.64, 728.43], capability: camera, duration: 58.0}
  - {name: task_101, position: [62.23, 946.67], capability: lidar, duration: 51.0}
  - {name: task_102, position: [473.49, 680.63], capability: sonar, duration: 57.0}
  - {name: task_103, position: [827.53, 277.79], capability: lidar, duration: 5.0}
  - {name: task_104, position: [833.39, 719.78], capability: gripper, duration: 35.0}
  - {name: task_105, position: [462.66, 926.21], capability: gripper, duration: 50.0}
  - {name: task_106, position: [969.41, 3.19], capability: gripper, duration: 35.0}
  - {name: task_107, position: [599.92, 5.4], capability: lidar, duration: 23.0}
  - {name: task_108, position: [442.52, 495.42], capability: lidar, duration: 60.0}
  - {name: task_109, position: [61.27, 604.7], capability: lidar, duration: 5.0}
  - {name: task_110, position: [186.31, 567.51], capability: camera, duration: 16.0}
  - {name: task_111, position: [867.51, 76.94], capability: sonar, duration: 59.0}
  - {name: task_112, position: [858.96, 221.47], capability: sonar, duration: 47.0}
  - {name: task_113, position: [147.09, 529.75], capability: sonar, duration: 41.0}
  - {name: task_114, position: [345.13, 688.15], capability: camera, duration: 40.0}
  - {name: task_115, position: [655.47, 926.14], capability: sonar, duration: 32.0}
  - {name: task_116, position: [870.26, 95.39], capability: camera, duration: 25.0}
  - {name: task_117, position: [2.28, 814.56], capability: gripper, duration: 29.0}
  - {name: task_118, position: [247.6, 651.76], capability: sonar, duration: 10.0}
  - {name: task_119, position: [672.01, 833.74], capability: gripper, duration: 43.0}
  - {name: task_120, position: [146.26, 235.16], capability: sonar, duration: 33.0}
  - {name: task_121, position: [983.53, 398.19], capability: gripper, duration: 57.0}
  - {name: task_122, position: [99.28, 246.45], capability: camera, duration: 44.0}
  - {name: task_123, position: [785.98, 287.38], capability: camera, duration: 38.0}
  - {name: task_124, position: [111.41, 23.36], capability: sonar, duration: 33.0}
  - {name: task_125, position: [894.43, 97.65], capability: sonar, duration: 14.0}
  - {name: task_126, position: [979.41, 170.65], capability: sonar, duration: 11.0}
  - {name: task_127, position: [738.53, 59.64], capability: gripper, duration: 50.0}
  - {name: task_128, position: [403.68, 429.4], capability: lidar, duration: 17.0}
  - {name: task_129, position: [959.5, 247.96], capability: lidar, duration: 28.0}
  - {name: task_130, position: [719.29, 582.88], capability: lidar, duration: 19.0}
  - {name: task_131, position: [506.21, 410.62], capability: lidar, duration: 57.0}
  - {name: task_132, position: [827.22, 841.58], capability: sonar, duration: 37.0}
  - {name: task_133, position: [282.45, 281.15], capability: lidar, duration: 25.0}
  - {name: task_134, position: [394.53, 615.73], capability: sonar, duration: 29.0}
  - {name: task_135, position: [543.78, 318.75], capability: sonar, duration: 24.0}
  - {name: task_136, position: [473.01, 344.17], capability: camera, duration: 14.0}
  - {name: task_137, position: [604.96, 464.33], capability: camera, duration: 25.0}
  - {name: task_138, position: [62.78, 738.56], capability: lidar, duration: 36.0}
  - {name: task_139, position: [580.37, 360.41], capability: gripper, duration: 56.0}
  - {name: task_140, position: [447.66, 995.92], capability: lidar, duration: 20.0}
  - {name: task_141, position: [688.08, 251.81], capability: gripper, duration: 18.0}
  - {name: task_142, position: [630.62, 571.62], capability: camera, duration: 46.0}
  - {name: task_143, position: [400.7, 327.01], capability: camera, duration: 12.0}
  - {name: task_144, position: [808.63, 251.19], capability: sonar, duration: 18.0}
  - {name: task_145, position: [688.94, 132.42], capability: gripper, duration: 17.0}
  - {name: task_146, position: [545.67, 203.71], capability: gripper, duration: 14.0}
  - {name: task_147, position: [986.72, 612.81], capability: gripper, duration: 53.0}
  - {name: task_148, position: [987.66, 655.87], capability: camera, duration: 26.0}
  - {name: task_149, position: [470.5, 411.09], capability: sonar, duration: 9.0}
