mission:
  name: problem_209
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [562.76, 737.91]
    capabilities: [camera, lidar]
  - name: agent_1
    position: [319.5, 296.1]
    capabilities: [camera, sonar, lidar]
  - name: agent_2
    position: [746.12, 30.83]
    capabilities: [lidar]
  - name: agent_3
    position: [389.59, 270.07]
    capabilities: [sonar]
  - name: agent_4
    position: [845.83, 355.53]
    capabilities: [lidar]
  - name: agent_5
    position: [993.78, 36.77]
    capabilities: [camera]
  - name: agent_6
    position: [53.59, 897.87]
    capabilities: [gripper, sonar, lidar]
  - name: agent_7
    position: [428.29, 266.89]
    capabilities: [gripper]
  - name: agent_8
    position: [371.52, 511.13]
    capabilities: [gripper, sonar]
  - name: agent_9
    position: [166.66, 727.7]
    capabilities: [camera, gripper]
tasks:
  - {name: task_0, position: [835.53, 187.87], capability: lidar, duration: 45.0}
  - {name: task_1, position: [601.46, 522.15], capability: gripper, duration: 47.0}
  - {name: task_2, position: [308.6, 172.53], capability: lidar, duration: 21.0}
  - {name: task_3, position: [418.97, 858.32], capability: gripper, duration: 6.0}
  - {name: task_4, position: [434.08, 800.12], capability: sonar, duration: 47.0}
  - {name: task_5, position: [179.06, 668.91], capability: lidar, duration: 57.0}
  - {name: task_6, position: [698.89, 900.34], capability: camera, duration: 46.0}
  - {name: task_7, position: [860.99, 435.87], capability: camera, duration: 50.0}
  - {name: task_8, position: [532.58, 99.86], capability: lidar, duration: 27.0}
  - {name: task_9, position: [457.7, 827.89], capability: lidar, duration: 31.0}
  - {name: task_10, position: [201.98, 996.37], capability: gripper, duration: 42.0}
  - {name: task_11, position: [763.5, 22.58], capability: gripper, duration: 19.0}
  - {name: task_12, position: [611.12, 815.22], capability: gripper, duration: 31.0}
  - {name: task_13, position: [102.05, 215.18], capability: lidar, duration: 42.0}
  - {name: task_14, position: [631.32, 813.89], capability: lidar, duration: 48.0}
  - {name: task_15, position: [80.82, 904.63], capability: camera, duration: 31.0}
  - {name: task_16, position: [147.03, 25.42], capability: gripper, duration: 33.0}
  - {name: task_17, position: [446.78, 249.18], capability: gripper, duration: 13.0}
  - {name: task_18, position: [877.19, 760.17], capability: sonar, duration: 40.0}
  - {name: task_19, position: [495.13, 545.61], capability: lidar, duration: 45.0}
  - {name: task_20, position: [18.41, 683.26], capability: camera, duration: 54.0}
  - {name: task_21, position: [856.11, 398.8], capability: sonar, duration: 8.0}
  - {name: task_22, position: [89.36, 243.78], capability: camera, duration: 59.0}
  - {name: task_23, position: [566.54, 190.97], capability: sonar, duration: 33.0}
  - {name: task_24, position: [164.53, 517.35], capability: sonar, duration: 59.0}
  - {name: task_25, position: [785.05, 330.45], capability: gripper, duration: 49.0}
  - {name: task_26, position: [520.72, 92.18], capability: gripper, duration: 7.0}
  - {name: task_27, position: [905.04, 526.59], capability: camera, duration: 45.0}
  - {name: task_28, position: [861.35, 574.57], capability: gripper, duration: 42.0}
  - {name: task_29, position: [48.53, 551.99], capability: lidar, duration: 55.0}
  - {name: task_30, position: [179.42, 697.5], capability: gripper, duration: 39.0}
  - {name: task_31, position: [245.33, 515.27], capability: camera, duration: 20.0}
  - {name: task_32, position: [241.23, 293.22], capability: sonar, duration: 25.0}
  - {name: task_33, position: [219.66, 720.87], capability: gripper, duration: 34.0}
  - {name: task_34, position: [0.49, 152.12], capability: gripper, duration: 57.0}
  - {name: task_35, position: [224.02, 968.28], capability: camera, duration: 27.0}
  - {name: task_36, position: [178.53, 144.16], capability: sonar, duration: 42.0}
  - {name: task_37, position: [199.73, 428.02], capability: gripper, duration: 53.0}
  - {name: task_38, position: [614.52, 295.8], capability: lidar, duration: 23.0}
  - {name: task_39, position: [83.86, 144.92], capability: sonar, duration: 15.0}
  - {name: task_40, position: [724.16, 362.44], capability: camera, duration: 28.0}
  - {name: task_41, position: [792.19, 597.38], capability: sonar, duration: 23.0}
  - {name: task_42, position: [791.14, 125.86], capability: sonar, duration: 33.0}
  - {name: task_43, position: [797.12, 653.71], capability: lidar, duration: 40.0}
  - {name: task_44, position: [584.85, 321.3], capability: sonar, duration: 28.0}
  - {name: task_45, position: [588.25, 646.99], capability: lidar, duration: 27.0}
  - {name: task_46, position: [237.07, 115.06], capability: sonar, duration: 37.0}
  - {name: task_47, position: [842.64, 448.82], capability: camera, duration: 39.0}
  - {name: task_48, position: [971.46, 660.35], capability: gripper, duration: 42.0}
  - {name: task_49, position: [281.9, 449.16], capability: gripper, duration: 41.0}
  - {name: task_50, position: [171.01, 668.89], capability: lidar, duration: 9.0}
  - {name: task_51, position: [441.88, 328.47], capability: sonar, duration: 45.0}
  - {name: task_52, position: [155.9, 288.59], capability: camera, duration: 11.0}
  - {name: task_53, position: [820.68, 288.79], capability: lidar, duration: 52.0}
  - {name: task_54, position: [111.04, 300.61], capability: lidar, duration: 41.0}
  - {name: task_55, position: [976.14, 213.78], capability: camera, duration: 22.0}
  - {name: task_56, position: [621.66, 286.09], capability: gripper, duration: 22.0}
  - {name: task_57, position: [627.43, 752.47], capability: camera, duration: 10.0}
  - {name: task_58, position: [233.56, 394.05], capability: sonar, duration: 41.0}
  - {name: task_59, position: [202.23, 226.55], capability: gripper, duration: 39.0}
  - {name: task_60, position: [852.31, 932.25], capability: camera, duration: 21.0}
  - {name: task_61, position: [104.51, 445.76], capability: camera, duration: 16.0}
  - {name: task_62, position: [862.48, 144.06], capability: gripper, duration: 40.0}
  - {name: task_63, position: [919.82, 415.79], capability: camera, duration: 8.0}
  - {name: task_64, position: [903.24, 338.06], capability: gripper, duration: 58.0}
  - {name: task_65, position: [35.73, 889.62], capability: camera, duration: 16.0}
  - {name: task_66, position: [230.96, 223.83], capability: gripper, duration: 50.0}
  - {name: task_67, position: [565.67, 287.92], capability: lidar, duration: 36.0}
  - {name: task_68, position: [539.5, 258.33], capability: sonar, duration: 37.0}
  - {name: task_69, position: [6.38, 930.73], capability: sonar, duration: 56.0}
  - {name: task_70, position: [439.09, 912.37], capability: gripper, duration: 58.0}
  - {name: task_71, position: [390.12, 125.22], capability: lidar, duration: 52.0}
  - {name: task_72, position: [919.51, 273.6], capability: lidar, duration: 18.0}
  - {name: task_73, position: [635.23, 447.73], capability: lidar, duration: 40.0}
  - {name: task_74, position: [163.83, 237.58], capability: gripper, duration: 12.0}
  - {name: task_75, position: [42.85, 911.42], capability: gripper, duration: 39.0}
  - {name: task_76, position: [184.66, 691.04], capability: camera, duration: 53.0}
  - {name: task_77, position: [523.68, 425.84], capability: gripper, duration: 24.0}
  - {name: task_78, position: [102.15, 452.27], capability: sonar, duration: 8.0}
  - {name: task_79, position: [289.24, 53.95], capability: gripper, duration: 46.0}
  - {name: task_80, position: [528.91, 215.14], capability: gripper, duration: 27.0}
  - {name: task_81, position: [189.66, 853.86], capability: sonar, duration: 58.0}
  - {name: task_82, position: [448.74, 614.06], capability: lidar, duration: 13.0}
  - {name: task_83, position: [670.77, 650.34], capability: camera, duration: 15.0}
  - {name: task_84, position: [774.91, 930.6], capability: camera, duration: 53.0}
  - {name: task_85, position: [251.2, 869.95], capability: lidar, duration: 32.0}
  - {name: task_86, position: [745.33, 69.28], capability: sonar, duration: 30.0}
  - {name: task_87, position: [660.25, 719.82], capability: camera, duration: 7.0}
  - {name: task_88, position: [396.94, 24.31], capability: camera, duration: 41.0}
  - {name: task_89, position: [849.56, 755.49], capability: lidar, duration: 28.0}
  - {name: task_90, position: [101.29, 285.18], capability: gripper, duration: 9.0}
  - {name: task_91, position: [874.51, 402.8], capability: lidar, duration: 7.0}
  - {name: task_92, position: [391.9, 356.11], capability: camera, duration: 48.0}
  - {name: task_93, position: [605.06, 17.24], capability: sonar, duration: 43.0}
  - {name: task_94, position: [401.94, 383.46], capability: sonar, duration: 20.0}
  - {name: task_95, position: [910.33, 345.18], capability: gripper, duration: 20.0}
  - {name: task_96, position: [41.65, 319.0], capability: sonar, duration: 46.0}
  - {name: task_97, position: [443.12, 764.47], capability: lidar, duration: 30.0}
  - {name: task_98, position: [777.06, 370.78], capability: camera, duration: 10.0}
  - {name: task_99, position: [462.32, 660.39], capability: lidar, duration: 24.0}
