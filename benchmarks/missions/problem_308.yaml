mission:
  name: problem_308
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [806.72, 154.85]
    capabilities: [camera, gripper, lidar]
  - name: agent_1
    position: [490.42, 544.88]
    capabilities: [camera, sonar, lidar]
  - name: agent_2
    position: [533.7, 156.2]
    capabilities: [lidar]
  - name: agent_3
    position: [699.9, 965.26]
    capabilities: [gripper]
  - name: agent_4
    position: [806.26, 871.1]
    capabilities: [gripper, lidar]
  - name: agent_5
    position: [176.51, 32.39]
    capabilities: [gripper, lidar]
  - name: agent_6
    position: [145.81, 777.27]
    capabilities: [gripper, sonar, lidar]
  - name: agent_7
    position: [15.69, 872.29]
    capabilities: [camera, gripper, sonar, lidar]
  - name: agent_8
    position: [909.99, 419.76]
    capabilities: [sonar, lidar]
  - name: agent_9
    position: [177.49, 67.05]
    capabilities: [camera, gripper, sonar]
tasks:
  - {name: task_0, position: [173.01, 702.49], capability: sonar, duration: 55.0}
  - {name: task_1, position: [328.61, 207.74], capability: sonar, duration: 13.0}
  - {name: task_2, position: [922.22, 24.1], capability: camera, duration: 51.0}
  - {name: task_3, position: [849.84, 934.49], capability: lidar, duration: 40.0}
  - {name: task_4, position: [230.39, 427.8], capability: sonar, duration: 43.0}
  - {name: task_5, position: [15.8, 167.42], capability: camera, duration: 30.0}
  - {name: task_6, position: [627.97, 269.56], capability: sonar, duration: 33.0}
  - {name: task_7, position: [41.79, 221.79], capability: lidar, duration: 59.0}
  - {name: task_8, position: [286.93, 922.18], capability: lidar, duration: 52.0}
  - {name: task_9, position: [812.27, 473.14], capability: camera, duration: 41.0}
  - {name: task_10, position: [24.93, 668.26], capability: camera, duration: 56.0}
  - {name: task_11, position: [450.46, 152.77], capability: sonar, duration: 27.0}
  - {name: task_12, position: [342.5, 792.53], capability: lidar, duration: 12.0}
  - {name: task_13, position: [857.72, 716.42], capability: gripper, duration: 24.0}
  - {name: task_14, position: [260.57, 682.17], capability: camera, duration: 25.0}
  - {name: task_15, position: [86.81, 458.51], capability: gripper, duration: 52.0}
  - {name: task_16, position: [331.53, 61.64], capability: lidar, duration: 44.0}
  - {name: task_17, position: [579.22, 517.7], capability: gripper, duration: 16.0}
  - {name: task_18, position: [180.14, 374.48], capability: sonar, duration: 17.0}
  - {name: task_19, position: [906.82, 878.95], capability: camera, duration: 47.0}
  - {name: task_20, position: [791.09, 82.66], capability: sonar, duration: 15.0}
  - {name: task_21, position: [230.18, 208.79], capability: gripper, duration: 43.0}
  - {name: task_22, position: [942.32, 975.32], capability: gripper, duration: 36.0}
  - {name: task_23, position: [568.51, 554.43], capability: camera, duration: 53.0}
  - {name: task_24, position: [117.06, 951.49], capability: camera, duration: 52.0}
  - {name: task_25, position: [130.33, 852.4], capability: sonar, duration: 17.0}
  - {name: task_26, position: [769.5, 921.22], capability: lidar, duration: 18.0}
  - {name: task_27, position: [720.7, 11.89], capability: gripper, duration: 12.0}
  - {name: task_28, position: [264.04, 55.04], capability: sonar, duration: 8.0}
  - {name: task_29, position: [182.13, 491.42], capability: lidar, duration: 18.0}
  - {name: task_30, position: [160.39, 36.81], capability: lidar, duration: 5.0}
  - {name: task_31, position: [504.57, 773.62], capability: gripper, duration: 60.0}
  - {name: task_32, position: [63.57, 787.89], capability: sonar, duration: 50.0}
  - {name: task_33, position: [627.1, 975.98], capability: gripper, duration: 59.0}
  - {name: task_34, position: [932.19, 61.42], capability: gripper, duration: 25.0}
  - {name: task_35, position: [122.1, 530.8], capability: camera, duration: 23.0}
  - {name: task_36, position: [683.96, 459.4], capability: lidar, duration: 31.0}
  - {name: task_37, position: [241.75, 33.56], capability: gripper, duration: 47.0}
  - {name: task_38, position: [615.45, 646.15], capability: gripper, duration: 32.0}
  - {name: task_39, position: [378.95, 760.02], capability: gripper, duration: 14.0}
  - {name: task_40, position: [287.95, 526.97], capability: lidar, duration: 43.0}
  - {name: task_41, position: [416.79, 588.8], capability: lidar, duration: 37.0}
  - {name: task_42, position: [132.37, 973.88], capability: lidar, duration: 32.0}
  - {name: task_43, position: [979.31, 7.71], capability: sonar, duration: 33.0}
  - {name: task_44, position: [432.8, 587.83], capability: gripper, duration: 60.0}
  - {name: task_45, position: [697.56, 336.62], capability: sonar, duration: 53.0}
  - {name: task_46, position: [621.67, 55.92], capability: gripper, duration: 46.0}
  - {name: task_47, position: [204.48, 678.31], capability: gripper, duration: 38.0}
  - {name: task_48, position: [808.2, 955.99], capability: sonar, duration: 38.0}
  - {name: task_49, position: [323.16, 58.86], capability: lidar, duration: 43.0}
  - {name: task_50, position: [285.37, 246.98], capability: sonar, duration: 44.0}
  - {name: task_51, position: [815.29, 1.3], capability: sonar, duration: 25.0}
  - {name: task_52, position: [544.56, 645.25], capability: camera, duration: 60.0}
  - {name: task_53, position: [260.5, 460.61], capability: camera, duration: 8.0}
  - {name: task_54, position: [367.74, 974.2], capability: gripper, duration: 51.0}
  - {name: task_55, position: [115.41, 74.57], capability: camera, duration: 52.0}
  - {name: task_56, position: [767.18, 772.72], capability: gripper, duration: 41.0}
  - {name: task_57, position: [738.77, 768.61], capability: camera, duration: 57.0}
  - {name: task_58, position: [26.95, 293.15], capability: camera, duration: 46.0}
  - {name: task_59, position: [373.81, 840.63], capability: gripper, duration: 9.0}
  - {name: task_60, position: [692.31, 317.12], capability: sonar, duration: 40.0}
  - {name: task_61, position: [300.67, 585.75], capability: camera, duration: 19.0}
  - {name: task_62, position: [136.56, 363.02], capability: camera, duration: 13.0}
  - {name: task_63, position: [9.08, 203.78], capability: gripper, duration: 52.0}
  - {name: task_64, position: [839.92, 267.38], capability: sonar, duration: 59.0}
  - {name: task_65, position: [320.55, 680.8], capability: camera, duration: 47.0}
  - {name: task_66, position: [564.57, 607.98], capability: sonar, duration: 15.0}
  - {name: task_67, position: [63.54, 88.43], capability: lidar, duration: 34.0}
  - {name: task_68, position: [70.6, 421.09], capability: camera, duration: 38.0}
  - {name: task_69, position: [559.56, 587.81], capability: lidar, duration: 30.0}
  - {name: task_70, position: [492.15, 800.55], capability: lidar, duration: 53.0}
  - {name: task_71, position: [995.63, 244.2], capability: lidar, duration: 28.0}
  - {name: task_72, position: [618.2, 780.56], capability: camera, duration: 24.0}
  - {name: task_73, position: [142.28, 366.45], capability: sonar, duration: 32.0}
  - {name: task_74, position: [696.78, 988.23], capability: gripper, duration: 14.0}
  - {name: task_75, position: [61.74, 980.46], capability: sonar, duration: 54.0}
  - {name: task_76, position: [593.68, 274.86], capability: camera, duration: 12.0}
  - {name: task_77, position: [813.89, 455.64], capability: camera, duration: 8.0}
  - {name: task_78, position: [852.1, 867.46], capability: lidar, duration: 17.0}
  - {name: task_79, position: [554.84, 494.48], capability: camera, duration: 18.0}
  - {name: task_80, position: [247.59, 251.84], capability: lidar, duration: 48.0}
  - {name: task_81, position: [121.0, 950.72], capability: gripper, duration: 20.0}
  - {name: task_82, position: [656.6, 664.73], capability: sonar, duration: 38.0}
  - {name: task_83, position: [449.36, 650.38], capability: lidar, duration: 24.0}
  - {name: task_84, position: [235.11, 407.07], capability: lidar, duration: 52.0}
  - {name: task_85, position: [721.22, 391.1], capability: camera, duration: 52.0}
  - {name: task_86, position: [176.57, 452.14], capability: gripper, duration: 35.0}
  - {name: task_87, position: [482.73, 44.15], capability: camera, duration: 9.0}
  - {name: task_88, position: [20.05, 989.81], capability: lidar, duration: 51.0}
  - {name: task_89, position: [650.16, 589.49], capability: lidar, duration: 18.0}
  - {name: task_90, position: [282.16, 661.37], capability: lidar, duration: 14.0}
  - {name: task_91, position: [51.57, 883.18], capability: gripper, duration: 54.0}
  - {name: task_92, position: [849.97, 780.13], capability: sonar, duration: 54.0}
  - {name: task_93, position: [602.66, 438.03], capability: camera, duration: 19.0}
  - {name: task_94, position: [219.73, 397.7], capability: sonar, duration: 36.0}
  - {name: task_95, position: [806.27, 99.94], capability: gripper, duration: 12.0}
  - {name: task_96, position: [350.4, 91.09], capability: camera, duration: 55.0}
  - {name: task_97, position: [294.27, 540.01], capability: camera, duration: 14.0}
  - {name: task_98, position: [63.91, 345.19], capability: lidar, duration: 35.0}
  - {name: task_99, position: [569.08, 677.43], capability: camera, duration: 55.0}
  - {name: task_100, position: [133.1, 903.19], capability: gripper, duration: 37.0}
  - {name: task_101, position: [640.28, 694.95], capability: lidar, duration: 48.0}
  - {name: task_102, position: [174.2, 615.17], capability: gripper, duration: 41.0}
  - {name: task_103, position: [819.41, 603.0], capability: camera, duration: 27.0}
  - {name: task_104, position: [920.43, 808.94], capability: gripper, duration: 31.0}
  - {name: task_105, position: [705.47, 582.93], capability: lidar, duration: 57.0}
  - {name: task_106, position: [234.48, 503.93], capability: lidar, duration: 54.0}
  - {name: task_107, position: [865.02, 60.96], capability: camera, duration: 55.0}
  - {name: task_108, position: [884.0, 804.46], capability: camera, duration: 24.0}
  - {name: task_109, position: [157.63, 222.22], capability: sonar, duration: 56.0}
  - {name: task_110, position: [537.62, 137.81], capability: gripper, duration: 21.0}
  - {name: task_111, position: [599.97, 329.48], capability: sonar, duration: 45.0}
  - {name: task_112, position: [535.48, 529.97], capability: camera, duration: 42.0}
  - {name: task_113, position: [806.67, 737.2], capability: sonar, duration: 49.0}
  - {name: task_114, position: [630.51, 119.07], capability: camera, duration: 50.0}
  - {name: task_115, position: [983.85, 226.75], capability: sonar, duration: 28.0}
  - {name: task_116, position: [388.31, 353.66], capability: lidar, duration: 23.0}
  - {name: task_117, position: [215.55, 838.45], capability: lidar, duration: 57.0}
  - {name: task_118, position: [927.07, 295.87], capability: sonar, duration: 51.0}
  - {name: task_119, position: [484.24, 625.84], capability: gripper, duration: 37.0}
  - {name: task_120, position: [613.25, 409.07], capability: camera, duration: 28.0}
  - {name: task_121, position: [952.98, 902.94], capability: sonar, duration: 42.0}
  - {name: task_122, position: [774.21, 702.51], capability: camera, duration: 7.0}
  - {name: task_123, position: [178.33, 763.47], capability: gripper, duration: 36.0}
  - {name: task_124, position: [868.07, 799.09], capability: lidar, duration: 29.0}
  - {name: task_125, position: [428.77, 215.32], capability: camera, duration: 54.0}
  - {name: task_126, position: [257.52, 212.44], capability: camera, duration: 41.0}
  - {name: task_127, position: [146.24, 428.56], capability: gripper, duration: 28.0}
  - {name: task_128, position: [570.94, 121.63], capability: lidar, duration: 23.0}
  - {name: task_129, position: [946.83, 143.59], capability: lidar, duration: 40.0}
  - {name: task_130, position: [749.37, 277.05], capability: camera, duration: 33.0}
  - {name: task_131, position: [355.4, 89.13], capability: gripper, duration: 16.0}
  - {name: task_132, position: [364.16, 149.77], capability: lidar, duration: 6.0}
  - {name: task_133, position: [245.96, 595.1], capability: gripper, duration: 44.0}
  - {name: task_134, position: [438.52, 625.4], capability: camera, duration: 32.0}
  - {name: task_135, position: [330.71, 479.2], capability: gripper, duration: 13.0}
  - {name: task_136, position: [735.99, 228.47], capability: camera, duration: 31.0}
  - {name: task_137, position: [973.32, 955.3], capability: gripper, duration: 6.0}
  - {name: task_138, position: [377.01, 211.26], capability: gripper, duration: 28.0}
  - {name: task_139, position: [376.3, 722.77], capability: gripper, duration: 43.0}
  - {name: task_140, position: [736.92, 321.18], capability: gripper, duration: 15.0}
  - {name: task_141, position: [784.62, 523.14], capability: gripper, duration: 22.0}
  - {name: task_142, position: [67.53, 427.28], capability: camera, duration: 58.0}
  - {name: task_143, position: [66.73, 271.86], capability: lidar, duration: 56.0}
  - {name: task_144, position: [916.32, 508.06], capability: lidar, duration: 6.0}
  - {name: task_145, position: [908.43, 599.5], capability: sonar, duration: 18.0}
  - {name: task_146, position: [482.84, 242.61], capability: gripper, duration: 51.0}
  - {name: task_147, position: [146.07, 689.45], capability: sonar, duration: 38.0}
  - {name: task_148, position: [370.38, 817.53], capability: sonar, duration: 21.0}
  - {name: task_149, position: [702.89, 152.59], capability: sonar, duration: 45.0}
