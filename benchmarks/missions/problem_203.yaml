mission:
  name: problem_203
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [469.13, 79.05]
    capabilities: [gripper, lidar]
  - name: agent_1
    position: [592.11, 915.66]
    capabilities: [camera, gripper, sonar]
  - name: agent_2
    position: [841.59, 430.57]
    capabilities: [camera, lidar]
  - name: agent_3
    position: [701.93, 737.37]
    capabilities: [gripper, sonar]
  - name: agent_4
    position: [457.03, 984.63]
    capabilities: [gripper, sonar]
  - name: agent_5
    position: [773.9, 247.88]
    capabilities: [lidar]
  - name: agent_6
    position: [707.94, 513.82]
    capabilities: [camera, lidar]
  - name: agent_7
    position: [18.12, 627.4]
    capabilities: [gripper]
  - name: agent_8
    position: [84.83, 273.4]
    capabilities: [gripper, sonar, lidar]
  - name: agent_9
    position: [506.53, 468.65]
    capabilities: [camera, sonar, lidar]
tasks:
  - {name: task_0, position: [544.02, 461.31], capability: gripper, duration: 57.0}
  - {name: task_1, position: [734.74, 921.39], capability: sonar, duration: 52.0}
  - {name: task_2, position: [698.8, 382.96], capability: sonar, duration: 60.0}
  - {name: task_3, position: [901.82, 916.47], capability: camera, duration: 33.0}
  - {name: task_4, position: [50.58, 645.39], capability: lidar, duration: 6.0}
  - {name: task_5, position: [7.96, 781.09], capability: gripper, duration: 50.0}
  - {name: task_6, position: [204.15, 424.14], capability: gripper, duration: 11.0}
  - {name: task_7, position: [613.99, 428.65], capability: camera, duration: 16.0}
  - {name: task_8, position: [399.75, 61.82], capability: gripper, duration: 29.0}
  - {name: task_9, position: [332.12, 4.43], capability: camera, duration: 6.0}
  - {name: task_10, position: [552.96, 960.91], capability: lidar, duration: 23.0}
  - {name: task_11, position: [618.39, 706.79], capability: gripper, duration: 26.0}
  - {name: task_12, position: [802.5, 753.77], capability: sonar, duration: 32.0}
  - {name: task_13, position: [539.09, 665.71], capability: lidar, duration: 14.0}
  - {name: task_14, position: [283.35, 6.66], capability: lidar, duration: 31.0}
  - {name: task_15, position: [681.74, 430.78], capability: gripper, duration: 5.0}
  - {name: task_16, position: [457.45, 158.49], capability: lidar, duration: 35.0}
  - {name: task_17, position: [183.15, 397.66], capability: camera, duration: 41.0}
  - {name: task_18, position: [766.89, 72.93], capability: gripper, duration: 23.0}
  - {name: task_19, position: [464.57, 663.01], capability: sonar, duration: 36.0}
  - {name: task_20, position: [144.39, 876.85], capability: lidar, duration: 42.0}
  - {name: task_21, position: [18.65, 560.23], capability: sonar, duration: 10.0}
  - {name: task_22, position: [826.93, 195.87], capability: lidar, duration: 29.0}
  - {name: task_23, position: [508.25, 434.89], capability: gripper, duration: 52.0}
  - {name: task_24, position: [154.27, 290.95], capability: camera, duration: 25.0}
  - {name: task_25, position: [545.76, 452.01], capability: gripper, duration: 27.0}
  - {name: task_26, position: [413.71, 478.33], capability: gripper, duration: 25.0}
  - {name: task_27, position: [72.9, 318.3], capability: sonar, duration: 17.0}
  - {name: task_28, position: [560.71, 62.91], capability: camera, duration: 39.0}
  - {name: task_29, position: [718.53, 823.36], capability: sonar, duration: 37.0}
  - {name: task_30, position: [73.44, 532.6], capability: camera, duration: 21.0}
  - {name: task_31, position: [228.47, 246.48], capability: camera, duration: 40.0}
  - {name: task_32, position: [390.15, 623.78], capability: lidar, duration: 38.0}
  - {name: task_33, position: [385.58, 481.76], capability: sonar, duration: 11.0}
  - {name: task_34, position: [311.76, 735.4], capability: gripper, duration: 6.0}
  - {name: task_35, position: [991.79, 153.88], capability: sonar, duration: 33.0}
  - {name: task_36, position: [209.67, 782.76], capability: lidar, duration: 42.0}
  - {name: task_37, position: [195.31, 167.83], capability: camera, duration: 43.0}
  - {name: task_38, position: [211.57, 519.25], capability: sonar, duration: 39.0}
  - {name: task_39, position: [260.5, 435.09], capability: lidar, duration: 16.0}
  - {name: task_40, position: [663.25, 150.13], capability: lidar, duration: 50.0}
  - {name: task_41, position: [106.41, 857.44], capability: sonar, duration: 6.0}
  - {name: task_42, position: [293.42, 360.68], capability: gripper, duration: 49.0}
  - {name: task_43, position: [656.72, 498.97], capability: sonar, duration: 12.0}
  - {name: task_44, position: [923.89, 248.07], capability: sonar, duration: 46.0}
  - {name: task_45, position: [832.06, 492.25], capability: lidar, duration: 26.0}
  - {name: task_46, position: [850.1, 968.19], capability: lidar, duration: 50.0}
  - {name: task_47, position: [818.02, 462.85], capability: lidar, duration: 51.0}
  - {name: task_48, position: [916.79, 165.77], capability: lidar, duration: 13.0}
  - {name: task_49, position: [239.04, 331.22], capability: camera, duration: 45.0}
  - {name: task_50, position: [410.71, 829.48], capability: lidar, duration: 21.0}
  - {name: task_51, position: [155.97, 508.51], capability: camera, duration: 30.0}
  - {name: task_52, position: [987.35, 582.52], capability: lidar, duration: 57.0}
  - {name: task_53, position: [380.24, 703.21], capability: camera, duration: 42.0}
  - {name: task_54, position: [175.98, 221.62], capability: gripper, duration: 9.0}
  - {name: task_55, position: [489.05, 608.32], capability: sonar, duration: 22.0}
  - {name: task_56, position: [763.9, 542.4], capability: lidar, duration: 11.0}
  - {name: task_57, position: [112.17, 178.03], capability: lidar, duration: 49.0}
  - {name: task_58, position: [307.49, 416.05], capability: gripper, duration: 19.0}
  - {name: task_59, position: [586.04, 696.01], capability: lidar, duration: 20.0}
  - {name: task_60, position: [270.42, 315.63], capability: sonar, duration: 24.0}
  - {name: task_61, position: [606.85, 537.94], capability: camera, duration: 42.0}
  - {name: task_62, position: [979.57, 639.03], capability: camera, duration: 36.0}
  - {name: task_63, position: [128.31, 629.47], capability: camera, duration: 18.0}
  - {name: task_64, position: [1.46, 232.73], capability: gripper, duration: 31.0}
  - {name: task_65, position: [474.26, 91.11], capability: lidar, duration: 49.0}
  - {name: task_66, position: [826.85, 373.43], capability: sonar, duration: 36.0}
  - {name: task_67, position: [975.36, 221.34], capability: sonar, duration: 6.0}
  - {name: task_68, position: [632.43, 834.12], capability: camera, duration: 28.0}
  - {name: task_69, position: [417.43, 704.19], capability: sonar, duration: 16.0}
  - {name: task_70, position: [310.71, 837.97], capability: lidar, duration: 45.0}
  - {name: task_71, position: [594.16, 440.85], capability: gripper, duration: 46.0}
  - {name: task_72, position: [892.0, 958.04], capability: lidar, duration: 43.0}
  - {name: task_73, position: [317.21, 243.61], capability: camera, duration: 19.0}
  - {name: task_74, position: [882.61, 279.97], capability: camera, duration: 24.0}
  - {name: task_75, position: [722.32, 95.66], capability: lidar, duration: 45.0}
  - {name: task_76, position: [775.89, 428.63], capability: camera, duration: 54.0}
  - {name: task_77, position: [147.98, 718.95], capability: lidar, duration: 51.0}
  - {name: task_78, position: [250.14, 761.52], capability: camera, duration: 57.0}
  - {name: task_79, position: [406.39, 314.2], capability: camera, duration: 20.0}
  - {name: task_80, position: [29.02, 376.45], capability: lidar, duration: 53.0}
  - {name: task_81, position: [614.27, 968.17], capability: sonar, duration: 33.0}
  - {name: task_82, position: [143.32, 311.4], capability: lidar, duration: 48.0}
  - {name: task_83, position: [594.06, 802.91], capability: gripper, duration: 46.0}
  - {name: task_84, position: [843.34, 275.99], capability: sonar, duration: 19.0}
  - {name: task_85, position: [883.12, 365.6], capability: gripper, duration: 9.0}
  - {name: task_86, position: [830.44, 966.48], capability: lidar, duration: 26.0}
  - {name: task_87, position: [391.24, 617.11], capability: lidar, duration: 12.0}
  - {name: task_88, position: [907.33, 791.16], capability: sonar, duration: 45.0}
  - {name: task_89, position: [908.62, 830.34], capability: gripper, duration: 44.0}
  - {name: task_90, position: [880.12, 905.63], capability: sonar, duration: 58.0}
  - {name: task_91, position: [392.05, 544.84], capability: lidar, duration: 26.0}
  - {name: task_92, position: [102.66, 689.31], capability: sonar, duration: 57.0}
  - {name: task_93, position: [896.52, 186.9], capability: lidar, duration: 42.0}
  - {name: task_94, position: [896.8, 773.18], capability: gripper, duration: 48.0}
  - {name: task_95, position: [908.32, 729.71], capability: camera, duration: 32.0}
  - {name: task_96, position: [465.83, 791.75], capability: lidar, duration: 16.0}
  - {name: task_97, position: [8.25, 470.89], capability: lidar, duration: 17.0}
  - {name: task_98, position: [193.86, 951.73], capability: sonar, duration: 13.0}
  - {name: task_99, position: [783.43, 981.01], capability: lidar, duration: 56.0}
