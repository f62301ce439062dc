mission:
  name: problem_3
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [690.64, 640.58]
    capabilities: [camera, sonar, lidar]
  - name: agent_1
    position: [210.17, 715.57]
    capabilities: [gripper]
  - name: agent_2
    position: [644.9, 754.51]
    capabilities: [gripper, sonar, lidar]
  - name: agent_3
    position: [897.45, 708.51]
    capabilities: [lidar]
  - name: agent_4
    position: [914.01, 980.73]
    capabilities: [sonar, lidar]
  - name: agent_5
    position: [12.04, 855.74]
    capabilities: [gripper]
  - name: agent_6
    position: [473.83, 580.56]
    capabilities: [camera, gripper, sonar, lidar]
  - name: agent_7
    position: [382.88, 541.39]
    capabilities: [gripper, lidar]
  - name: agent_8
    position: [442.16, 817.05]
    capabilities: [camera, lidar]
  - name: agent_9
    position: [863.3, 630.73]
    capabilities: [camera]
tasks:
  - {name: task_0, position: [587.34, 727.57], capability: lidar, duration: 28.0}
  - {name: task_1, position: [408.46, 6.49], capability: gripper, duration: 49.0}
  - {name: task_2, position: [872.75, 417.51], capability: camera, duration: 54.0}
  - {name: task_3, position: [303.37, 756.02], capability: lidar, duration: 22.0}
  - {name: task_4, position: [657.55, 361.41], capability: sonar, duration: 27.0}
  - {name: task_5, position: [343.37, 208.45], capability: sonar, duration: 38.0}
  - {name: task_6, position: [396.6, 533.85], capability: gripper, duration: 46.0}
  - {name: task_7, position: [745.27, 712.12], capability: gripper, duration: 38.0}
  - {name: task_8, position: [383.8, 266.88], capability: lidar, duration: 52.0}
  - {name: task_9, position: [526.84, 283.45], capability: camera, duration: 17.0}
  - {name: task_10, position: [449.54, 526.88], capability: lidar, duration: 50.0}
  - {name: task_11, position: [990.37, 527.89], capability: lidar, duration: 39.0}
  - {name: task_12, position: [632.28, 560.64], capability: camera, duration: 39.0}
  - {name: task_13, position: [668.56, 592.9], capability: camera, duration: 45.0}
  - {name: task_14, position: [304.2, 90.78], capability: lidar, duration: 11.0}
  - {name: task_15, position: [85.53, 643.75], capability: lidar, duration: 24.0}
  - {name: task_16, position: [40.77, 409.6], capability: gripper, duration: 33.0}
  - {name: task_17, position: [153.21, 22.63], capability: gripper, duration: 29.0}
  - {name: task_18, position: [56.15, 48.17], capability: gripper, duration: 43.0}
  - {name: task_19, position: [536.44, 450.23], capability: gripper, duration: 6.0}
  - {name: task_20, position: [619.61, 189.25], capability: gripper, duration: 59.0}
  - {name: task_21, position: [220.16, 634.59], capability: sonar, duration: 41.0}
  - {name: task_22, position: [377.95, 554.11], capability: camera, duration: 41.0}
  - {name: task_23, position: [453.32, 895.89], capability: gripper, duration: 56.0}
  - {name: task_24, position: [554.55, 334.56], capability: gripper, duration: 23.0}
  - {name: task_25, position: [453.44, 752.42], capability: sonar, duration: 31.0}
  - {name: task_26, position: [429.45, 353.22], capability: sonar, duration: 8.0}
  - {name: task_27, position: [836.58, 449.35], capability: sonar, duration: 12.0}
  - {name: task_28, position: [103.99, 392.58], capability: lidar, duration: 30.0}
  - {name: task_29, position: [876.91, 468.31], capability: lidar, duration: 55.0}
  - {name: task_30, position: [187.27, 119.98], capability: camera, duration: 19.0}
  - {name: task_31, position: [801.95, 568.1], capability: camera, duration: 47.0}
  - {name: task_32, position: [436.81, 835.53], capability: sonar, duration: 58.0}
  - {name: task_33, position: [954.19, 675.44], capability: camera, duration: 31.0}
  - {name: task_34, position: [722.92, 877.85], capability: gripper, duration: 31.0}
  - {name: task_35, position: [90.86, 19.77], capability: sonar, duration: 46.0}
  - {name: task_36, position: [729.72, 993.83], capability: lidar, duration: 33.0}
  - {name: task_37, position: [456.51, 263.76], capability: camera, duration: 30.0}
  - {name: task_38, position: [131.52, 311.21], capability: sonar, duration: 47.0}
  - {name: task_39, position: [69.54, 204.84], capability: gripper, duration: 44.0}
  - {name: task_40, position: [698.41, 654.77], capability: lidar, duration: 28.0}
  - {name: task_41, position: [52.15, 922.84], capability: sonar, duration: 26.0}
  - {name: task_42, position: [870.57, 844.41], capability: sonar, duration: 40.0}
  - {name: task_43, position: [359.32, 984.13], capability: camera, duration: 27.0}
  - {name: task_44, position: [192.35, 381.15], capability: lidar, duration: 14.0}
  - {name: task_45, position: [522.69, 445.86], capability: camera, duration: 27.0}
  - {name: task_46, position: [506.31, 479.8], capability: sonar, duration: 27.0}
  - {name: task_47, position: [400.2, 641.78], capability: camera, duration: 34.0}
  - {name: task_48, position: [190.2, 208.94], capability: sonar, duration: 23.0}
  - {name: task_49, position: [425.69, 674.75], capability: sonar, duration: 16.0}
  - {name: task_50, position: [233.38, 670.98], capability: lidar, duration: 28.0}
  - {name: task_51, position: [61.32, 709.32], capability: camera, duration: 13.0}
  - {name: task_52, position: [721.49, 116.42], capability: lidar, duration: 44.0}
  - {name: task_53, position: [704.47, 946.21], capability: sonar, duration: 11.0}
  - {name: task_54, position: [855.42, 944.47], capability: camera, duration: 8.0}
  - {name: task_55, position: [930.22, 641.59], capability: gripper, duration: 58.0}
  - {name: task_56, position: [195.47, 589.82], capability: camera, duration: 32.0}
  - {name: task_57, position: [61.58, 769.85], capability: lidar, duration: 8.0}
  - {name: task_58, position: [655.01, 701.46], capability: gripper, duration: 28.0}
  - {name: task_59, position: [252.56, 956.64], capability: sonar, duration: 36.0}
  - {name: task_60, position: [561.9, 320.29], capability: sonar, duration: 59.0}
  - {name: task_61, position: [872.46, 706.68], capability: lidar, duration: 45.0}
  - {name: task_62, position: [825.3, 383.59], capability: camera, duration: 6.0}
  - {name: task_63, position: [157.57, 593.44], capability: lidar, duration: 39.0}
  - {name: task_64, position: [397.74, 680.33], capability: sonar, duration: 26.0}
  - {name: task_65, position: [379.59, 677.2], capability: gripper, duration: 50.0}
  - {name: task_66, position: [182.48, 945.52], capability: gripper, duration: 26.0}
  - {name: task_67, position: [559.19, 26.76], capability: camera, duration: 23.0}
  - {name: task_68, position: [489.28, 415.12], capability: lidar, duration: 6.0}
  - {name: task_69, position: [674.6, 864.35], capability: sonar, duration: 31.0}
  - {name: task_70, position: [129.05, 390.87], capability: sonar, duration: 54.0}
  - {name: task_71, position: [997.97, 713.55], capability: lidar, duration: 34.0}
  - {name: task_72, position: [712.34, 293.25], capability: gripper, duration: 44.0}
  - {name: task_73, position: [862.15, 287.56], capability: camera, duration: 34.0}
  - {name: task_74, position: [606.74, 226.86], capability: gripper, duration: 42.0}
  - {name: task_75, position: [528.32, 760.06], capability: lidar, duration: 17.0}
  - {name: task_76, position: [110.34, 487.6], capability: gripper, duration: 50.0}
  - {name: task_77, position: [719.41, 251.36], capability: gripper, duration: 29.0}
  - {name: task_78, position: [202.95, 610.19], capability: sonar, duration: 21.0}
  - {name: task_79, position: [264.32, 552.5], capability: lidar, duration: 10.0}
  - {name: task_80, position: [616.48, 929.82], capability: lidar, duration: 11.0}
  - {name: task_81, position: [828.21, 574.45], capability: gripper, duration: 53.0}
  - {name: task_82, position: [147.39, 732.44], capability: sonar, duration: 57.0}
  - {name: task_83, position: [883.57, 107.17], capability: sonar, duration: 48.0}
  - {name: task_84, position: [422.72, 605.04], capability: lidar, duration: 11.0}
  - {name: task_85, position: [477.61, 265.11], capability: gripper, duration: 32.0}
  - {name: task_86, position: [543.12, 337.73], capability: sonar, duration: 49.0}
  - {name: task_87, position: [713.75, 603.63], capability: sonar, duration: 55.0}
  - {name: task_88, position: [71.19, 524.96], capability: lidar, duration: 20.0}
  - {name: task_89, position: [746.86, 524.39], capability: sonar, duration: 57.0}
  - {name: task_90, position: [375.16, 567.57], capability: sonar, duration: 5.0}
  - {name: task_91, position: [269.57, 115.23], capability: sonar, duration: 39.0}
  - {name: task_92, position: [239.57, 459.97], capability: lidar, duration: 21.0}
  - {name: task_93, position: [606.82, 282.82], capability: gripper, duration: 11.0}
  - {name: task_94, position: [860.62, 827.07], capability: gripper, duration: 53.0}
  - {name: task_95, position: [65.46, 973.51], capability: lidar, duration: 7.0}
  - {name: task_96, position: [388.6, 930.83], capability: camera, duration: 8.0}
  - {name: task_97, position: [53.0, 176.23], capability: sonar, duration: 53.0}
  - {name: task_98, position: [512.8, 919.72], capability: lidar, duration: 27.0}
  - {name: task_99, position: [35.62, 661.57], capability: lidar, duration: 33.0}
  - {name: task_100, position: [69.23, 881.63], capability: sonar, duration: 54.0}
  - {name: task_101, position: [63.48, 557.2], capability: sonar, duration: 42.0}
  - {name: task_102, position: [704.86, 583.36], capability: sonar, duration: 25.0}
  - {name: task_103, position: [276.4, 275.6], capability: gripper, duration: 26.0}
  - {name: task_104, position: [773.54, 299.86], capability: lidar, duration: 33.0}
  - {name: task_105, position: [714.34, 937.84], capability: sonar, duration: 57.0}
  - {name: task_106, position: [815.02, 710.9], capability: sonar, duration: 26.0}
  - {name: task_107, position: [781.11, 718.42], capability: sonar, duration: 22.0}
  - {name: task_108, position: [965.12, 38.37], capability: lidar, duration: 24.0}
  - {name: task_109, position: [850.81, 169.1], capability: gripper, duration: 50.0}
  - {name: task_110, position: [693.73, 111.44], capability: lidar, duration: 28.0}
  - {name: task_111, position: [684.96, 771.45], capability: sonar, duration: 53.0}
  - {name: task_112, position: [320.04, 143.68], capability: sonar, duration: 49.0}
  - {name: task_113, position: [901.89, 904.15], capability: lidar, duration: 9.0}
  - {name: task_114, position: [247.65, 856.08], capability: sonar, duration: 18.0}
  - {name: task_115, position: [701.05, 650.11], capability: camera, duration: 8.0}
  - {name: task_116, position: [407.41, 469.03], capability: lidar, duration: 19.0}
  - {name: task_117, position: [82.4, 971.63], capability: camera, duration: 18.0}
  - {name: task_118, position: [123.3, 492.18], capability: camera, duration: 14.0}
  - {name: task_119, position: [560.49, 794.97], capability: camera, duration: 11.0}
  - {name: task_120, position: [100.67, 82.05], capability: gripper, duration: 38.0}
  - {name: task_121, position: [241.63, 66.49], capability: lidar, duration: 21.0}
  - {name: task_122, position: [201.09, 915.89], capability: camera, duration: 32.0}
  - {name: task_123, position: [713.79, 395.18], capability: gripper, duration: 60.0}
  - {name: task_124, position: [373.1, 44.77], capability: lidar, duration: 23.0}
  - {name: task_125, position: [644.89, 233.95], capability: gripper, duration: 16.0}
  - {name: task_126, position: [400.25, 571.8], capability: lidar, duration: 25.0}
  - {name: task_127, position: [334.99, 300.41], capability: sonar, duration: 48.0}
  - {name: task_128, position: [872.01, 715.23], capability: gripper, duration: 17.0}
  - {name: task_129, position: [937.73, 36.05], capability: camera, duration: 36.0}
  - {name: task_130, position: [935.45, 445.63], capability: lidar, duration: 57.0}
  - {name: task_131, position: [79.45, 89.19], capability: sonar, duration: 55.0}
  - {name: task_132, position: [450.94, 72.48], capability: sonar, duration: 53.0}
  - {name: task_133, position: [510.22, 795.33], capability: camera, duration: 49.0}
  - {name: task_134, position: [300.49, 432.54], capability: lidar, duration: 53.0}
  - {name: task_135, position: [786.77, 155.82], capability: camera, duration: 37.0}
  - {name: task_136, position: [137.94, 332.57], capability: lidar, duration: 58.0}
  - {name: task_137, position: [651.51, 172.16], capability: camera, duration: 27.0}
  - {name: task_138, position: [852.19, 357.24], capability: sonar, duration: 18.0}
  - {name: task_139, position: [645.53, 552.01], capability: sonar, duration: 20.0}
  - {name: task_140, position: [530.15, 5.39], capability: gripper, duration: 31.0}
  - {name: task_141, position: [517.61, 907.36], capability: gripper, duration: 13.0}
  - {name: task_142, position: [909.2, 852.78], capability: camera, duration: 11.0}
  - {name: task_143, position: [345.74, 398.56], capability: gripper, duration: 59.0}
  - {name: task_144, position: [915.01, 469.64], capability: gripper, duration: 30.0}
  - {name: task_145, position: [477.91, 378.21], capability: lidar, duration: 54.0}
  - {name: task_146, position: [653.57, 917.45], capability: sonar, duration: 28.0}
  - {name: task_147, position: [983.48, 933.45], capability: camera, duration: 5.0}
  - {name: task_148, position: [986.04, 552.8], capability: sonar, duration: 15.0}
  - {name: task_149, position: [997.37, 234.88], capability: lidar, duration: 6.0}
