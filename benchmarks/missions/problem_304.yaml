mission:
  name: problem_304
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [30.4, 47.98]
    capabilities: [camera]
  - name: agent_1
    position: [231.96, 61.85]
    capabilities: [camera, sonar]
  - name: agent_2
    position: [69.43, 745.3]
    capabilities: [gripper, sonar, lidar]
  - name: agent_3
    position: [703.8, 847.21]
    capabilities: [camera, lidar]
  - name: agent_4
    position: [109.99, 950.44]
    capabilities: [camera, gripper, sonar]
  - name: agent_5
    position: [371.67, 835.87]
    capabilities: [camera, gripper, sonar]
  - name: agent_6
    position: [386.12, 975.12]
    capabilities: [camera, lidar]
  - name: agent_7
    position: [273.07, 725.22]
    capabilities: [camera]
  - name: agent_8
    position: [453.67, 314.08]
    capabilities: [camera, sonar, lidar]
  - name: agent_9
    position: [548.88, 547.54]
    capabilities: [gripper]
tasks:
  - {name: task_0, position: [876.78, 159.62], capability: gripper, duration: 53.0}
  - {name: task_1, position: [100.05, 709.19], capability: camera, duration: 28.0}
  - {name: task_2, position: [665.42, 743.69], capability: sonar, duration: 26.0}
  - {name: task_3, position: [453.65, 114.65], capability: lidar, duration: 40.0}
  - {name: task_4, position: [801.05, 281.57], capability: gripper, duration: 42.0}
  - {name: task_5, position: [986.22, 818.39], capability: camera, duration: 33.0}
  - {name: task_6, position: [241.05, 950.74], capability: sonar, duration: 8.0}
  - {name: task_7, position: [486.44, 750.47], capability: gripper, duration: 41.0}
  - {name: task_8, position: [277.64, 844.11], capability: sonar, duration: 13.0}
  - {name: task_9, position: [512.86, 297.0], capability: lidar, duration: 38.0}
  - {name: task_10, position: [118.13, 542.34], capability: gripper, duration: 15.0}
  - {name: task_11, position: [628.16, 774.13], capability: lidar, duration: 45.0}
  - {name: task_12, position: [174.69, 894.92], capability: sonar, duration: 18.0}
  - {name: task_13, position: [559.94, 82.45], capability: sonar, duration: 27.0}
  - {name: task_14, position: [27.59, 756.44], capability: lidar, duration: 58.0}
  - {name: task_15, position: [647.83, 576.59], capability: gripper, duration: 42.0}
  - {name: task_16, position: [694.45, 848.55], capability: lidar, duration: 18.0}
  - {name: task_17, position: [416.26, 240.97], capability: camera, duration: 56.0}
  - {name: task_18, position: [672.42, 197.44], capability: sonar, duration: 28.0}
  - {name: task_19, position: [987.51, 742.39], capability: lidar, duration: 9.0}
  - {name: task_20, position: [175.41, 650.8], capability: camera, duration: 52.0}
  - {name: task_21, position: [486.88, 122.34], capability: camera, duration: 36.0}
  - {name: task_22, position: [942.05, 174.37], capability: camera, duration: 21.0}
  - {name: task_23, position: [791.09, 904.3], capability: sonar, duration: 25.0}
  - {name: task_24, position: [94.46, 937.15], capability: camera, duration: 28.0}
  - {name: task_25, position: [541.72, 633.52], capability: gripper, duration: 27.0}
  - {name: task_26, position: [229.95, 802.42], capability: sonar, duration: 29.0}
  - {name: task_27, position: [366.54, 873.24], capability: gripper, duration: 56.0}
  - {name: task_28, position: [636.32, 939.77], capability: camera, duration: 57.0}
  - {name: task_29, position: [776.02, 503.79], capability: gripper, duration: 53.0}
  - {name: task_30, position: [536.73, 149.27], capability: sonar, duration: 55.0}
  - {name: task_31, position: [987.73, 921.49], capability: camera, duration: 45.0}
  - {name: task_32, position: [560.84, 20.19], capability: camera, duration: 44.0}
  - {name: task_33, position: [245.62, 737.09], capability: sonar, duration: 44.0}
  - {name: task_34, position: [347.51, 375.32], capability: sonar, duration: 17.0}
  - {name: task_35, position: [951.7, 714.38], capability: sonar, duration: 23.0}
  - {name: task_36, position: [952.82, 162.24], capability: sonar, duration: 45.0}
  - {name: task_37, position: [743.11, 985.14], capability: sonar, duration: 54.0}
  - {name: task_38, position: [99.4, 149.59], capability: gripper, duration: 12.0}
  - {name: task_39, position: [810.88, 694.6], capability: gripper, duration: 57.0}
  - {name: task_40, position: [140.2, 449.03], capability: camera, duration: 10.0}
  - {name: task_41, position: [170.72, 31.97], capability: sonar, duration: 39.0}
  - {name: task_42, position: [541.3, 926.05], capability: sonar, duration: 22.0}
  - {name: task_43, position: [342.38, 292.58], capability: sonar, duration: 39.0}
  - {name: task_44, position: [932.45, 212.49], capability: lidar, duration: 29.0}
  - {name: task_45, position: [667.07, 257.25], capability: lidar, duration: 30.0}
  - {name: task_46, position: [896.49, 633.59], capability: lidar, duration: 25.0}
  - {name: task_47, position: [419.21, 99.76], capability: camera, duration: 13.0}
  - {name: task_48, position: [196.73, 373.98], capability: sonar, duration: 58.0}
  - {name: task_49, position: [868.11, 155.07], capability: lidar, duration: 33.0}
  - {name: task_50, position: [109.81, 975.62], capability: sonar, duration: 19.0}
  - {name: task_51, position: [194.7, 99.05], capability: lidar, duration: 36.0}
  - {name: task_52, position: [107.79, 633.92], capability: gripper, duration: 37.0}
  - {name: task_53, position: [335.97, 754.33], capability: gripper, duration: 14.0}
  - {name: task_54, position: [756.64, 455.69], capability: camera, duration: 27.0}
  - {name: task_55, position: [321.09, 221.01], capability: lidar, duration: 8.0}
  - {name: task_56, position: [33.5, 466.52], capability: gripper, duration: 34.0}
  - {name: task_57, position: [789.46, 134.28], capability: camera, duration: 45.0}
  - {name: task_58, position: [412.27, 606.19], capability: gripper, duration: 43.0}
  - {name: task_59, position: [197.26, 444.48], capability: camera, duration: 60.0}
  - {name: task_60, position: [378.08, 818.09], capability: lidar, duration: 21.0}
  - {name: task_61, position: [498.88, 474.31], capability: lidar, duration: 29.0}
  - {name: task_62, position: [313.53, 3.96], capability: camera, duration: 53.0}
  - {name: task_63, position: [645.15, 274.95], capability: gripper, duration: 51.0}
  - {name: task_64, position: [26.71, 766.11], capability: gripper, duration: 40.0}
  - {name: task_65, position: [924.81, 170.66], capability: sonar, duration: 5.0}
  - {name: task_66, position: [267.98, 4.33], capability: gripper, duration: 40.0}
  - {name: task_67, position: [646.97, 808.18], capability: sonar, duration: 53.0}
  - {name: task_68, position: [516.14, 46.76], capability: sonar, duration: 57.0}
  - {name: task_69, position: [92.5, 641.57], capability: sonar, duration: 20.0}
  - {name: task_70, position: [76.7, 17.03], capability: sonar, duration: 52.0}
  - {name: task_71, position: [411.5, 943.57], capability: gripper, duration: 44.0}
  - {name: task_72, position: [188.12, 384.4], capability: lidar, duration: 25.0}
  - {name: task_73, position: [844.03, 494.83], capability: gripper, duration: 45.0}
  - {name: task_74, position: [436.95, 405.39], capability: camera, duration: 20.0}
  - {name: task_75, position: [534.64, 722.45], capability: gripper, duration: 30.0}
  - {name: task_76, position: [679.05, 230.57], capability: camera, duration: 8.0}
  - {name: task_77, position: [366.9, 69.27], capability: lidar, duration: 38.0}
  - {name: task_78, position: [310.72, 129.59], capability: gripper, duration: 33.0}
  - {name: task_79, position: [730.8, 955.46], capability: gripper, duration: 57.0}
  - {name: task_80, position: [318.58, 744.85], capability: lidar, duration: 27.0}
  - {name: task_81, position: [163.58, 766.46], capability: sonar, duration: 19.0}
  - {name: task_82, position: [719.61, 676.62], capability: camera, duration: 7.0}
  - {name: task_83, position: [161.61, 885.66], capability: camera, duration: 36.0}
  - {name: task_84, position: [68.76, 248.53], capability: camera, duration: 41.0}
  - {name: task_85, position: [875.21, 869.06], capability: camera, duration: 32.0}
  - {name: task_86, position: [757.07, 843.1], capability: lidar, duration: 30.0}
  - {name: task_87, position: [156.31, 61.97], capability: sonar, duration: 56.0}
  - {name: task_88, position: [520.84, 355.43], capability: sonar, duration: 25.0}
  - {name: task_89, position: [288.26, 328.51], capability: camera, duration: 15.0}
  - {name: task_90, position: [348.59, 268.07], capability: camera, duration: 37.0}
  - {name: task_91, position: [832.71, 525.07], capability: sonar, duration: 34.0}
  - {name: task_92, position: [410.29, 127.27], capability: lidar, duration: 31.0}
  - {name: task_93, position: [508.5, 349.74], capability: sonar, duration: 21.0}
  - {name: task_94, position: [576.13, 751.05], capability: sonar, duration: 59.0}
  - {name: task_95, position: [782.22, 262.93], capability: gripper, duration: 29.0}
  - {name: task_96, position: [639.16, 314.87], capability: gripper, duration: 18.0}
  - {name: task_97, position: [111.86, 863.8], capability: lidar, duration: 12.0}
  - {name: task_98, position: [71.79, 771.11], capability: lidar, duration: 43.0}
  - {name: task_99, position: [974.38, 577.48], capability: lidar, duration: 20.0}
  - {name: task_100, position: [92.79, 973.76], capability: camera, duration: 50.0}
  - {name: task_101, position: [542.4, 671.59], capability: gripper, duration: 51.0}
  - {name: task_102, position: [188.44, 919.99], capability: sonar, duration: 37.0}
  - {name: task_103, position: [561.56, 631.26], capability: gripper, duration: 14.0}
  - {name: task_104, position: [782.85, 169.58], capability: lidar, duration: 59.0}
  - {name: task_105, position: [432.44, 409.63], capability: sonar, duration: 17.0}
  - {name: task_106, position: [420.99, 822.99], capability: lidar, duration: 34.0}
  - {name: task_107, position: [775.19, 887.74], capability: sonar, duration: 8.0}
  - {name: task_108, position: [54.98, 471.91], capability: sonar, duration: 28.0}
  - {name: task_109, position: [671.89, 586.16], capability: lidar, duration: 53.0}
  - {name: task_110, position: [952.92, 272.48], capability: lidar, duration: 9.0}
  - {name: task_111, position: [155.82, 858.4], capability: sonar, duration: 58.0}
  - {name: task_112, position: [195.32, 544.27], capability: sonar, duration: 10.0}
  - {name: task_113, position: [999.18, 443.23], capability: lidar, duration: 54.0}
  - {name: task_114, position: [193.81, 481.14], capability: camera, duration: 50.0}
  - {name: task_115, position: [908.85, 404.83], capability: lidar, duration: 32.0}
  - {name: task_116, position: [401.79, 66.54], capability: sonar, duration: 18.0}
  - {name: task_117, position: [567.35, 819.56], capability: camera, duration: 31.0}
  - {name: task_118, position: [891.23, 535.35], capability: camera, duration: 33.0}
  - {name: task_119, position: [994.89, 474.94], capability: camera, duration: 17.0}
  - {name: task_120, position: [580.89, 870.88], capability: sonar, duration: 24.0}
  - {name: task_121, position: [944.86, 939.89], capability: lidar, duration: 57.0}
  - {name: task_122, position: [339.53, 756.64], capability: camera, duration: 44.0}
  - {name: task_123, position: [980.34, 407.83], capability: lidar, duration: 33.0}
  - {name: task_124, position: [590.13, 675.66], capability: camera, duration: 47.0}
  - {name: task_125, position: [540.95, 490.76], capability: sonar, duration: 40.0}
  - {name: task_126, position: [236.27, 870.36], capability: camera, duration: 25.0}
  - {name: task_127, position: [586.11, 40.87], capability: camera, duration: 20.0}
  - {name: task_128, position: [434.69, 415.78], capability: camera, duration: 60.0}
  - {name: task_129, position: [306.99, 144.98], capability: camera, duration: 51.0}
  - {name: task_130, position: [66.27, 374.14], capability: lidar, duration: 45.0}
  - {name: task_131, position: [79.25, 941.11], capability: sonar, duration: 12.0}
  - {name: task_132, position: [779.9, 984.27], capability: gripper, duration: 38.0}
  - {name: task_133, position: [345.08, 488.55], capability: camera, duration: 47.0}
  - {name: task_134, position: [945.48, 426.65], capability: camera, duration: 46.0}
  - {name: task_135, position: [953.8, 791.65], capability: gripper, duration: 27.0}
  - {name: task_136, position: [251.12, 470.96], capability: lidar, duration: 44.0}
  - {name: task_137, position: [647.71, 769.73], capability: sonar, duration: 24.0}
  - {name: task_138, position: [478.99, 619.07], capability: camera, duration: 10.0}
  - {name: task_139, position: [818.43, 680.09], capability: sonar, duration: 46.0}
  - {name: task_140, position: [226.87, 428.96], capability: gripper, duration: 51.0}
  - {name: task_141, position: [638.16, 379.43], capability: gripper, duration: 44.0}
  - {name: task_142, position: [118.85, 916.58], capability: lidar, duration: 48.0}
  - {name: task_143, position: [619.2, 220.96], capability: lidar, duration: 58.0}
  - {name: task_144, position: [625.95, 482.54], capability: gripper, duration: 9.0}
  - {name: task_145, position: [257.56, 953.65], capability: camera, duration: 20.0}
  - {name: task_146, position: [567.25, 488.54], capability: gripper, duration: 42.0}
  - {name: task_147, position: [658.19, 975.44], capability: gripper, duration: 53.0}
  - {name: task_148, position: [900.9, 160.85], capability: sonar, duration: 18.0}
  - {name: task_149, position: [714.21, 468.36], capability: sonar, duration: 33.0}
