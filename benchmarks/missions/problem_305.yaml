mission:
  name: problem_305
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [980.79, 835.12]
    capabilities: [camera, sonar, lidar]
  - name: agent_1
    position: [888.62, 575.44]
    capabilities: [camera, gripper, sonar]
  - name: agent_2
    position: [391.12, 729.35]
    capabilities: [sonar]
  - name: agent_3
    position: [264.61, 797.51]
    capabilities: [sonar]
  - name: agent_4
    position: [40.09, 927.86]
    capabilities: [camera, sonar, lidar]
  - name: agent_5
    position: [387.56, 643.43]
    capabilities: [camera, gripper, sonar, lidar]
  - name: agent_6
    position: [812.67, 763.47]
    capabilities: [camera, gripper, lidar]
  - name: agent_7
    position: [813.06, 577.8]
    capabilities: [camera]
  - name: agent_8
    position: [141.28, 752.44]
    capabilities: [camera, gripper, sonar, lidar]
  - name: agent_9
    position: [935.35, 795.5]
    capabilities: [camera, sonar, lidar]
tasks:
  - {name: task_0, position: [555.33, 379.24], capability: lidar, duration: 33.0}
  - {name: task_1, position: [749.36, 77.36], capability: sonar, duration: 47.0}
  - {name: task_2, position: [934.81, 938.27], capability: sonar, duration: 56.0}
  - {name: task_3, position: [537.4, 423.73], capability: sonar, duration: 14.0}
  - {name: task_4, position: [978.22, 640.57], capability: camera, duration: 37.0}
  - {name: task_5, position: [627.9, 514.7], capability: camera, duration: 47.0}
  - {name: task_6, position: [405.29, 702.09], capability: sonar, duration: 18.0}
  - {name: task_7, position: [378.64, 815.99], capability: lidar, duration: 48.0}
  - {name: task_8, position: [836.51, 870.2], capability: lidar, duration: 50.0}
  - {name: task_9, position: [234.6, 809.01], capability: camera, duration: 58.0}
  - {name: task_10, position: [900.2, 227.36], capability: lidar, duration: 22.0}
  - {name: task_11, position: [102.6, 717.41], capability: sonar, duration: 5.0}
  - {name: task_12, position: [383.01, 363.44], capability: sonar, duration: 57.0}
  - {name: task_13, position: [86.87, 128.19], capability: camera, duration: 51.0}
  - {name: task_14, position: [846.13, 784.07], capability: gripper, duration: 32.0}
  - {name: task_15, position: [628.4, 143.4], capability: lidar, duration: 13.0}
  - {name: task_16, position: [403.37, 165.89], capability: gripper, duration: 9.0}
  - {name: task_17, position: [275.96, 735.58], capability: gripper, duration: 11.0}
  - {name: task_18, position: [192.42, 146.95], capability: gripper, duration: 45.0}
  - {name: task_19, position: [109.09, 494.84], capability: lidar, duration: 45.0}
  - {name: task_20, position: [425.21, 485.1], capability: lidar, duration: 58.0}
  - {name: task_21, position: [919.16, 387.37], capability: lidar, duration: 20.0}
  - {name: task_22, position: [652.51, 188.67], capability: camera, duration: 31.0}
  - {name: task_23, position: [592.99, 142.04], capability: sonar, duration: 32.0}
  - {name: task_24, position: [966.04, 929.16], capability: gripper, duration: 55.0}
  - {name: task_25, position: [737.68, 454.85], capability: gripper, duration: 29.0}
  - {name: task_26, position: [981.04, 123.23], capability: lidar, duration: 36.0}
  - {name: task_27, position: [409.41, 489.98], capability: lidar, duration: 42.0}
  - {name: task_28, position: [199.08, 612.17], capability: sonar, duration: 58.0}
  - {name: task_29, position: [757.27, 990.32], capability: sonar, duration: 52.0}
  - {name: task_30, position: [478.6, 356.95], capability: lidar, duration: 58.0}
  - {name: task_31, position: [900.64, 534.18], capability: lidar, duration: 38.0}
  - {name: task_32, position: [525.64, 91.98], capability: gripper, duration: 43.0}
  - {name: task_33, position: [621.25, 342.51], capability: lidar, duration: 13.0}
  - {name: task_34, position: [293.13, 669.2], capability: gripper, duration: 25.0}
  - {name: task_35, position: [820.7, 128.78], capability: lidar, duration: 53.0}
  - {name: task_36, position: [365.78, 498.71], capability: camera, duration: 14.0}
  - {name: task_37, position: [494.54, 301.61], capability: sonar, duration: 23.0}
  - {name: task_38, position: [981.71, 827.36], capability: camera, duration: 56.0}
  - {name: task_39, position: [660.97, 575.45], capability: sonar, duration: 41.0}
  - {name: task_40, position: [183.29, 9.08], capability: gripper, duration: 48.0}
  - {name: task_41, position: [923.22, 353.08], capability: sonar, duration: 36.0}
  - {name: task_42, position: [601.92, 795.44], capability: lidar, duration: 30.0}
  - {name: task_43, position: [146.02, 238.8], capability: camera, duration: 19.0}
  - {name: task_44, position: [910.57, 967.54], capability: sonar, duration: 36.0}
  - {name: task_45, position: [690.36, 873.48], capability: sonar, duration: 32.0}
  - {name: task_46, position: [884.95, 360.69], capability: camera, duration: 42.0}
  - {name: task_47, position: [618.25, 826.98], capability: camera, duration: 37.0}
  - {name: task_48, position: [194.05, 746.16], capability: sonar, duration: 45.0}
  - {name: task_49, position: [946.61, 864.47], capability: gripper, duration: 38.0}
  - {name: task_50, position: [499.09, 259.56], capability: gripper, duration: 6.0}
  - {name: task_51, position: [700.42, 693.32], capability: lidar, duration: 27.0}
  - {name: task_52, position: [493.25, 681.82], capability: lidar, duration: 8.0}
  - {name: task_53, position: [637.85, 146.93], capability: sonar, duration: 59.0}
  - {name: task_54, position: [146.61, 386.78], capability: sonar, duration: 16.0}
  - {name: task_55, position: [38.81, 19.31], capability: gripper, duration: 32.0}
  - {name: task_56, position: [553.83, 25.77], capability: gripper, duration: 51.0}
  - {name: task_57, position: [940.04, 413.2], capability: sonar, duration: 25.0}
  - {name: task_58, position: [999.31, 936.33], capability: sonar, duration: 17.0}
  - {name: task_59, position: [793.15, 354.37], capability: camera, duration: 29.0}
  - {name: task_60, position: [985.06, 498.81], capability: lidar, duration: 47.0}
  - {name: task_61, position: [111.78, 548.31], capability: gripper, duration: 11.0}
  - {name: task_62, position: [71.89, 809.69], capability: lidar, duration: 41.0}
  - {name: task_63, position: [182.07, 673.79], capability: gripper, duration: 15.0}
  - {name: task_64, position: [555.21, 992.7], capability: gripper, duration: 17.0}
  - {name: task_65, position: [775.93, 647.43], capability: gripper, duration: 54.0}
  - {name: task_66, position: [533.57, 599.05], capability: gripper, duration: 50.0}
  - {name: task_67, position: [277.44, 838.42], capability: lidar, duration: 32.0}
  - {name: task_68, position: [9.46, 99.89], capability: sonar, duration: 33.0}
  - {name: task_69, position: [106.91, 308.07], capability: sonar, duration: 57.0}
  - {name: task_70, position: [972.12, 27.08], capability: gripper, duration: 53.0}
  - {name: task_71, position: [336.18, 706.28], capability: camera, duration: 17.0}
  - {name: task_72, position: [938.83, 972.08], capability: gripper, duration: 14.0}
  - {name: task_73, position: [542.16, 52.49], capability: sonar, duration: 59.0}
  - {name: task_74, position: [593.4, 901.44], capability: camera, duration: 23.0}
  - {name: task_75, position: [614.19, 503.31], capability: camera, duration: 15.0}
  - {name: task_76, position: [3.68, 476.05], capability: gripper, duration: 12.0}
  - {name: task_77, position: [581.32, 244.04], capability: gripper, duration: 37.0}
  - {name: task_78, position: [418.28, 360.84], capability: gripper, duration: 44.0}
  - {name: task_79, position: [793.81, 62.44], capability: camera, duration: 28.0}
  - {name: task_80, position: [189.66, 847.41], capability: lidar, duration: 24.0}
  - {name: task_81, position: [570.08, 509.03], capability: gripper, duration: 42.0}
  - {name: task_82, position: [71.06, 568.88], capability: sonar, duration: 11.0}
  - {name: task_83, position: [371.53, 725.67], capability: gripper, duration: 30.0}
  - {name: task_84, position: [296.16, 128.97], capability: camera, duration: 58.0}
  - {name: task_85, position: [584.09, 249.59], capability: lidar, duration: 10.0}
  - {name: task_86, position: [163.04, 956.9], capability: gripper, duration: 33.0}
  - {name: task_87, position: [252.12, 718.03], capability: camera, duration: 53.0}
  - {name: task_88, position: [751.32, 662.3], capability: sonar, duration: 41.0}
  - {name: task_89, position: [595.59, 489.62], capability: gripper, duration: 26.0}
  - {name: task_90, position: [672.67, 405.22], capability: sonar, duration: 50.0}
  - {name: task_91, position: [73.78, 150.77], capability: lidar, duration: 23.0}
  - {name: task_92, position: [475.22, 461.92], capability: sonar, duration: 30.0}
  - {name: task_93, position: [509.26, 45.44], capability: sonar, duration: 51.0}
  - {name: task_94, position: [867.71, 505.69], capability: sonar, duration: 59.0}
  - {name: task_95, position: [173.02, 690.07], capability: gripper, duration: 57.0}
  - {name: task_96, position: [223.3, 410.2], capability: sonar, duration: 23.0}
  - {name: task_97, position: [993.15, 736.59], capability: lidar, duration: 18.0}
  - {name: task_98, position: [700.87, 226.21], capability: lidar, duration: 48.0}
  - {name: task_99, position: [66.87, 861.02], capability: lidar, duration: 31.0}
  - {name: task_100, position: [488.36, 37.53], capability: gripper, duration: 36.0}
  - {name: task_101, position: [660.49, 295.27], capability: lidar, duration: 58.0}
  - {name: task_102, position: [714.4, 737.08], capability: lidar, duration: 36.0}
  - {name: task_103, position: [857.61, 181.73], capability: camera, duration: 31.0}
  - {name: task_104, position: [322.29, 730.41], capability: camera, duration: 23.0}
  - {name: task_105, position: [548.6, 72.93], capability: lidar, duration: 44.0}
  - {name: task_106, position: [302.79, 86.8], capability: lidar, duration: 29.0}
  - {name: task_107, position: [459.76, 738.7], capability: lidar, duration: 48.0}
  - {name: task_108, position: [840.42, 576.75], capability: lidar, duration: 58.0}
  - {name: task_109, position: [661.45, 545.55], capability: sonar, duration: 35.0}
  - {name: task_110, position: [854.59, 339.12], capability: gripper, duration: 48.0}
  - {name: task_111, position: [472.12, 775.3], capability: camera, duration: 19.0}
  - {name: task_112, position: [864.33, 890.99], capability: camera, duration: 14.0}
  - {name: task_113, position: [822.04, 855.5], capability: sonar, duration: 23.0}
  - {name: task_114, position: [520.02, 744.07], capability: camera, duration: 35.0}
  - {name: task_115, position: [725.09, 238.26], capability: gripper, duration: 59.0}
  - {name: task_116, position: [551.31, 645.48], capability: sonar, duration: 7.0}
  - {name: task_117, position: [68.11, 521.96], capability: lidar, duration: 17.0}
  - {name: task_118, position: [226.8, 973.56], capability: lidar, duration: 41.0}
  - {name: task_119, position: [825.09, 540.36], capability: camera, duration: 32.0}
  - {name: task_120, position: [520.86, 0.24], capability: lidar, duration: 21.0}
  - {name: task_121, position: [610.07, 691.38], capability: camera, duration: 46.0}
  - {name: task_122, position: [618.95, 801.3], capability: camera, duration: 8.0}
  - {name: task_123, position: [726.86, 329.97], capability: sonar, duration: 56.0}
  - {name: task_124, position: [367.29, 856.4], capability: camera, duration: 57.0}
  - {name: task_125, position: [180.7, 56.67], capability: lidar, duration: 26.0}
  - {name: task_126, position: [281.42, 534.43], capability: lidar, duration: 58.0}
  - {name: task_127, position: [461.71, 400.92], capability: camera, duration: 35.0}
  - {name: task_128, position: [586.62, 867.56], capability: sonar, duration: 59.0}
  - {name: task_129, position: [248.8, 71.72], capability: gripper, duration: 37.0}
  - {name: task_130, position: [637.89, 993.33], capability: sonar, duration: 45.0}
  - {name: task_131, position: [482.4, 889.65], capability: camera, duration: 51.0}
  - {name: task_132, position: [543.81, 684.71], capability: camera, duration: 34.0}
  - {name: task_133, position: [445.68, 965.07], capability: gripper, duration: 43.0}
  - {name: task_134, position: [100.14, 365.39], capability: sonar, duration: 35.0}
  - {name: task_135, position: [875.33, 599.62], capability: sonar, duration: 19.0}
  - {name: task_136, position: [589.8, 209.7], capability: camera, duration: 10.0}
  - {name: task_137, position: [269.94, 6.93], capability: gripper, duration: 23.0}
  - {name: task_138, position: [322.22, 302.39], capability: camera, duration: 10.0}
  - {name: task_139, position: [491.23, 220.62], capability: camera, duration: 16.0}
  - {name: task_140, position: [905.92, 525.69], capability: sonar, duration: 51.0}
  - {name: task_141, position: [798.58, 169.44], capability: lidar, duration: 32.0}
  - {name: task_142, position: [322.75, 588.09], capability: gripper, duration: 18.0}
  - {name: task_143, position: [265.99, 862.87], capability: lidar, duration: 50.0}
  - {name: task_144, position: [990.59, 339.31], capability: camera, duration: 8.0}
  - {name: task_145, position: [537.86, 434.27], capability: lidar, duration: 58.0}
  - {name: task_146, position: [80.92, 873.5], capability: lidar, duration: 12.0}
  - {name: task_147, position: [501.38, 934.05], capability: lidar, duration: 36.0}
  - {name: task_148, position: [470.95, 180.92], capability: gripper, duration: 22.0}
  - {name: task_149, position: [171.23, 764.5], capability: camera, duration: 56.0}
