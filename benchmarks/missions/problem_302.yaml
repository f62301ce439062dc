mission:
  name: problem_302
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [595.78, 483.66]
    capabilities: [gripper]
  - name: agent_1
    position: [64.29, 401.85]
    capabilities: [camera, gripper, lidar]
  - name: agent_2
    position: [185.68, 54.13]
    capabilities: [camera, sonar, lidar]
  - name: agent_3
    position: [751.62, 43.44]
    capabilities: [camera, gripper, lidar]
  - name: agent_4
    position: [702.22, 438.74]
    capabilities: [gripper, sonar, lidar]
  - name: agent_5
    position: [37.96, 5.57]
    capabilities: [gripper, sonar, lidar]
  - name: agent_6
    position: [725.45, 833.92]
    capabilities: [gripper, sonar, lidar]
  - name: agent_7
    position: [72.52, 879.37]
    capabilities: [gripper, sonar]
  - name: agent_8
    position: [692.25, 600.26]
    capabilities: [camera, gripper, lidar]
  - name: agent_9
    position: [359.04, 95.96]
    capabilities: [lidar]
tasks:
  - {name: task_0, position: [724.24, 689.36], capability: lidar, duration: 56.0}
  - {name: task_1, position: [156.76, 334.9], capability: gripper, duration: 44.0}
  - {name: task_2, position: [33.4, 515.09], capability: sonar, duration: 42.0}
  - {name: task_3, position: [477.59, 630.35], capability: camera, duration: 14.0}
  - {name: task_4, position: [846.93, 921.04], capability: sonar, duration: 26.0}
  - {name: task_5, position: [433.75, 22.41], capability: sonar, duration: 17.0}
  - {name: task_6, position: [825.61, 412.17], capability: lidar, duration: 33.0}
  - {name: task_7, position: [653.83, 80.02], capability: gripper, duration: 57.0}
  - {name: task_8, position: [153.96, 275.54], capability: gripper, duration: 10.0}
  - {name: task_9, position: [731.29, 651.93], capability: lidar, duration: 35.0}
  - {name: task_10, position: [550.73, 814.79], capability: gripper, duration: 59.0}
  - {name: task_11, position: [891.15, 817.56], capability: camera, duration: 29.0}
  - {name: task_12, position: [539.63, 824.93], capability: lidar, duration: 13.0}
  - {name: task_13, position: [684.4, 395.01], capability: lidar, duration: 11.0}
  - {name: task_14, position: [691.69, 887.62], capability: gripper, duration: 6.0}
  - {name: task_15, position: [145.76, 564.07], capability: camera, duration: 17.0}
  - {name: task_16, position: [232.41, 777.44], capability: gripper, duration: 45.0}
  - {name: task_17, position: [837.85, 111.88], capability: lidar, duration: 49.0}
  - {name: task_18, position: [879.57, 791.83], capability: sonar, duration: 52.0}
  - {name: task_19, position: [810.06, 583.66], capability: lidar, duration: 46.0}
  - {name: task_20, position: [474.1, 85.48], capability: camera, duration: 22.0}
  - {name: task_21, position: [489.38, 599.03], capability: camera, duration: 47.0}
  - {name: task_22, position: [919.44, 272.87], capability: lidar, duration: 48.0}
  - {name: task_23, position: [373.61, 728.55], capability: gripper, duration: 34.0}
  - {name: task_24, position: [356.08, 659.79], capability: gripper, duration: 22.0}
  - {name: task_25, position: [99.07, 468.22], capability: gripper, duration: 26.0}
  - {name: task_26, position: [32.54, 620.18], capability: gripper, duration: 56.0}
  - {name: task_27, position: [452.05, 332.62], capability: camera, duration: 11.0}
  - {name: task_28, position: [737.6, 245.77], capability: sonar, duration: 25.0}
  - {name: task_29, position: [455.43, 998.81], capability: sonar, duration: 42.0}
  - {name: task_30, position: [727.84, 611.32], capability: gripper, duration: 27.0}
  - {name: task_31, position: [961.72, 707.33], capability: sonar, duration: 21.0}
  - {name: task_32, position: [678.97, 400.12], capability: lidar, duration: 51.0}
  - {name: task_33, position: [767.92, 839.24], capability: camera, duration: 44.0}
  - {name: task_34, position: [767.69, 691.33], capability: lidar, duration: 29.0}
  - {name: task_35, position: [194.04, 144.84], capability: sonar, duration: 28.0}
  - {name: task_36, position: [259.32, 313.18], capability: gripper, duration: 15.0}
  - {name: task_37, position: [551.69, 627.35], capability: gripper, duration: 47.0}
  - {name: task_38, position: [20.53, 469.71], capability: lidar, duration: 6.0}
  - {name: task_39, position: [137.22, 927.59], capability: camera, duration: 8.0}
  - {name: task_40, position: [644.98, 899.86], capability: lidar, duration: 13.0}
  - {name: task_41, position: [426.38, 709.95], capability: lidar, duration: 10.0}
  - {name: task_42, position: [198.33, 888.2], capability: sonar, duration: 39.0}
  - {name: task_43, position: [630.28, 32.43], capability: lidar, duration: 42.0}
  - {name: task_44, position: [83.12, 742.48], capability: camera, duration: 9.0}
  - {name: task_45, position: [266.57, 947.28], capability: sonar, duration: 15.0}
  - {name: task_46, position: [123.93, 440.52], capability: sonar, duration: 52.0}
  - {name: task_47, position: [689.34, 755.25], capability: gripper, duration: 48.0}
  - {name: task_48, position: [693.6, 59.55], capability: camera, duration: 13.0}
  - {name: task_49, position: [67.73, 42.0], capability: gripper, duration: 45.0}
  - {name: task_50, position: [908.82, 881.2], capability: sonar, duration: 26.0}
  - {name: task_51, position: [861.21, 480.49], capability: gripper, duration: 22.0}
  - {name: task_52, position: [674.08, 823.34], capability: lidar, duration: 46.0}
  - {name: task_53, position: [181.62, 877.98], capability: lidar, duration: 59.0}
  - {name: task_54, position: [168.47, 950.19], capability: gripper, duration: 34.0}
  - {name: task_55, position: [908.57, 908.77], capability: lidar, duration: 32.0}
  - {name: task_56, position: [331.34, 462.86], capability: lidar, duration: 18.0}
  - {name: task_57, position: [972.35, 293.92], capability: camera, duration: 32.0}
  - {name: task_58, position: [785.12, 751.33], capability: lidar, duration: 24.0}
  - {name: task_59, position: [360.34, 188.21], capability: gripper, duration: 27.0}
  - {name: task_60, position: [309.13, 868.94], capability: camera, duration: 14.0}
  - {name: task_61, position: [902.05, 175.75], capability: lidar, duration: 36.0}
  - {name: task_62, position: [75.52, 668.93], capability: sonar, duration: 41.0}
  - {name: task_63, position: [446.98, 929.42], capability: gripper, duration: 38.0}
  - {name: task_64, position: [561.51, 399.16], capability: lidar, duration: 59.0}
  - {name: task_65, position: [292.04, 142.56], capability: sonar, duration: 42.0}
  - {name: task_66, position: [950.49, 315.06], capability: gripper, duration: 5.0}
  - {name: task_67, position: [962.07, 370.56], capability: lidar, duration: 36.0}
  - {name: task_68, position: [621.0, 659.43], capability: lidar, duration: 39.0}
  - {name: task_69, position: [678.72, 60.08], capability: sonar, duration: 45.0}
  - {name: task_70, position: [359.91, 728.05], capability: sonar, duration: 32.0}
  - {name: task_71, position: [365.36, 451.75], capability: gripper, duration: 30.0}
  - {name: task_72, position: [791.97, 8.64], capability: lidar, duration: 28.0}
  - {name: task_73, position: [586.45, 93.18], capability: sonar, duration: 18.0}
  - {name: task_74, position: [62.09, 878.07], capability: sonar, duration: 37.0}
  - {name: task_75, position: [915.23, 223.74], capability: lidar, duration: 12.0}
  - {name: task_76, position: [457.69, 151.38], capability: sonar, duration: 28.0}
  - {name: task_77, position: [777.26, 946.75], capability: camera, duration: 25.0}
  - {name: task_78, position: [894.52, 394.78], capability: lidar, duration: 18.0}
  - {name: task_79, position: [19.38, 429.26], capability: camera, duration: 57.0}
  - {name: task_80, position: [793.04, 430.78], capability: camera, duration: 39.0}
  - {name: task_81, position: [190.91, 748.11], capability: lidar, duration: 57.0}
  - {name: task_82, position: [933.51, 307.13], capability: lidar, duration: 26.0}
  - {name: task_83, position: [875.41, 968.15], capability: gripper, duration: 60.0}
  - {name: task_84, position: [130.29, 362.07], capability: camera, duration: 51.0}
  - {name: task_85, position: [895.86, 661.22], capability: gripper, duration: 19.0}
  - {name: task_86, position: [509.45, 707.56], capability: camera, duration: 45.0}
  - {name: task_87, position: [316.94, 790.69], capability: sonar, duration: 31.0}
  - {name: task_88, position: [856.04, 351.27], capability: camera, duration: 48.0}
  - {name: task_89, position: [44.34, 805.63], capability: camera, duration: 50.0}
  - {name: task_90, position: [599.79, 870.61], capability: camera, duration: 36.0}
  - {name: task_91, position: [881.41, 415.62], capability: lidar, duration: 31.0}
  - {name: task_92, position: [303.85, 593.69], capability: lidar, duration: 23.0}
  - {name: task_93, position: [601.15, 322.21], capability: gripper, duration: 19.0}
  - {name: task_94, position: [884.55, 186.69], capability: sonar, duration: 11.0}
  - {name: task_95, position: [931.21, 344.62], capability: gripper, duration: 11.0}
  - {name: task_96, position: [902.01, 763.95], capability: sonar, duration: 39.0}
  - {name: task_97, position: [358.78, 230.74], capability: camera, duration: 12.0}
  - {name: task_98, position: [997.47, 303.91], capability: gripper, duration: 28.0}
  - {name: task_99, position: [346.07, 477.01], capability: sonar, duration: 50.0}
  - {name: task_100, position: [607.62, 455.97], capability: lidar, duration: 26.0}
  - {name: task_101, position: [770.46, 303.66], capability: lidar, duration: 43.0}
  - {name: task_102, position: [863.79, 760.94], capability: gripper, duration: 29.0}
  - {name: task_103, position: [785.68, 158.76], capability: camera, duration: 27.0}
  - {name: task_104, position: [805.91, 166.12], capability: sonar, duration: 16.0}
  - {name: task_105, position: [894.7, 277.55], capability: camera, duration: 16.0}
  - {name: task_106, position: [192.42, 779.7], capability: camera, duration: 12.0}
  - {name: task_107, position: [382.37, 234.3], capability: sonar, duration: 23.0}
  - {name: task_108, position: [814.74, 727.55], capability: sonar, duration: 11.0}
  - {name: task_109, position: [696.62, 690.77], capability: lidar, duration: 37.0}
  - {name: task_110, position: [584.4, 463.61], capability: gripper, duration: 47.0}
  - {name: task_111, position: [231.89, 413.51], capability: gripper, duration: 32.0}
  - {name: task_112, position: [209.1, 203.14], capability: lidar, duration: 54.0}
  - {name: task_113, position: [39.16, 551.43], capability: gripper, duration: 32.0}
  - {name: task_114, position: [781.84, 659.82], capability: lidar, duration: 42.0}
  - {name: task_115, position: [915.69, 653.31], capability: sonar, duration: 40.0}
  - {name: task_116, position: [762.86, 11.19], capability: sonar, duration: 7.0}
  - {name: task_117, position: [160.1, 429.35], capability: lidar, duration: 26.0}
  - {name: task_118, position: [143.67, 92.35], capability: gripper, duration: 40.0}
  - {name: task_119, position: [369.94, 644.35], capability: gripper, duration: 52.0}
  - {name: task_120, position: [741.82, 426.15], capability: sonar, duration: 21.0}
  - {name: task_121, position: [643.29, 162.66], capability: lidar, duration: 23.0}
  - {name: task_122, position: [782.85, 800.08], capability: lidar, duration: 42.0}
  - {name: task_123, position: [899.59, 518.25], capability: lidar, duration: 38.0}
  - {name: task_124, position: [463.78, 782.92], capability: lidar, duration: 32.0}
  - {name: task_125, position: [309.73, 781.02], capability: camera, duration: 10.0}
  - {name: task_126, position: [135.0, 142.16], capability: gripper, duration: 45.0}
  - {name: task_127, position: [807.01, 325.38], capability: sonar, duration: 30.0}
  - {name: task_128, position: [311.0, 463.06], capability: gripper, duration: 33.0}
  - {name: task_129, position: [814.97, 397.15], capability: gripper, duration: 10.0}
  - {name: task_130, position: [904.98, 276.24], capability: lidar, duration: 40.0}
  - {name: task_131, position: [259.12, 43.72], capability: sonar, duration: 15.0}
  - {name: task_132, position: [551.53, 429.77], capability: lidar, duration: 52.0}
  - {name: task_133, position: [668.38, 856.86], capability: camera, duration: 22.0}
  - {name: task_134, position: [229.55, 251.74], capability: camera, duration: 43.0}
  - {name: task_135, position: [901.95, 715.84], capability: gripper, duration: 15.0}
  - {name: task_136, position: [971.12, 133.94], capability: camera, duration: 19.0}
  - {name: task_137, position: [987.15, 720.51], capability: camera, duration: 55.0}
  - {name: task_138, position: [4.74, 812.12], capability: sonar, duration: 24.0}
  - {name: task_139, position: [871.1, 913.59], capability: lidar, duration: 45.0}
  - {name: task_140, position: [418.49, 720.88], capability: sonar, duration: 43.0}
  - {name: task_141, position: [609.46, 217.28], capability: lidar, duration: 49.0}
  - {name: task_142, position: [838.84, 891.05], capability: gripper, duration: 38.0}
  - {name: task_143, position: [308.56, 11.29], capability: lidar, duration: 6.0}
  - {name: task_144, position: [186.91, 655.79], capability: lidar, duration: 58.0}
  - {name: task_145, position: [286.26, 112.41], capability: camera, duration: 54.0}
  - {name: task_146, position: [61.13, 157.34], capability: sonar, duration: 35.0}
  - {name: task_147, position: [179.39, 865.04], capability: gripper, duration: 13.0}
  - {name: task_148, position: [448.71, 328.52], capability: lidar, duration: 16.0}
  - {name: task_149, position: [260.48, 862.45], capability: lidar, duration: 55.0}
