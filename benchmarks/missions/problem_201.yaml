mission:
  name: problem_201
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [218.31, 619.43]
    capabilities: [gripper, sonar]
  - name: agent_1
    position: [682.64, 746.88]
    capabilities: [camera, lidar]
  - name: agent_2
    position: [35.09, 2.93]
    capabilities: [sonar]
  - name: agent_3
    position: [398.86, 112.15]
    capabilities: [camera, gripper, sonar]
  - name: agent_4
    position: [723.88, 847.27]
    capabilities: [gripper, lidar]
  - name: agent_5
    position: [766.83, 255.01]
    capabilities: [gripper]
  - name: agent_6
    position: [245.09, 996.69]
    capabilities: [camera, sonar]
  - name: agent_7
    position: [935.46, 960.69]
    capabilities: [gripper, sonar]
  - name: agent_8
    position: [892.9, 921.28]
    capabilities: [gripper, sonar, lidar]
  - name: agent_9
    position: [881.95, 433.74]
    capabilities: [camera, lidar]
tasks:
  - {name: task_0, position: [720.72, 908.47], capability: lidar, duration: 28.0}
  - {name: task_1, position: [197.73, 581.73], capability: gripper, duration: 37.0}
  - {name: task_2, position: [469.32, 605.43], capability: lidar, duration: 16.0}
  - {name: task_3, position: [178.15, 151.37], capability: camera, duration: 43.0}
  - {name: task_4, position: [553.78, 387.51], capability: lidar, duration: 18.0}
  - {name: task_5, position: [919.45, 67.84], capability: lidar, duration: 53.0}
  - {name: task_6, position: [881.06, 843.38], capability: lidar, duration: 47.0}
  - {name: task_7, position: [233.96, 611.28], capability: camera, duration: 7.0}
  - {name: task_8, position: [588.12, 951.17], capability: lidar, duration: 48.0}
  - {name: task_9, position: [573.26, 303.31], capability: gripper, duration: 7.0}
  - {name: task_10, position: [152.35, 320.91], capability: sonar, duration: 49.0}
  - {name: task_11, position: [115.52, 846.99], capability: sonar, duration: 15.0}
  - {name: task_12, position: [227.58, 317.69], capability: camera, duration: 36.0}
  - {name: task_13, position: [309.1, 195.42], capability: gripper, duration: 21.0}
  - {name: task_14, position: [134.18, 783.98], capability: lidar, duration: 18.0}
  - {name: task_15, position: [513.07, 103.65], capability: gripper, duration: 41.0}
  - {name: task_16, position: [649.14, 937.09], capability: camera, duration: 15.0}
  - {name: task_17, position: [369.14, 555.31], capability: lidar, duration: 54.0}
  - {name: task_18, position: [572.72, 589.77], capability: camera, duration: 48.0}
  - {name: task_19, position: [230.08, 636.06], capability: gripper, duration: 13.0}
  - {name: task_20, position: [946.11, 31.04], capability: sonar, duration: 22.0}
  - {name: task_21, position: [554.02, 978.48], capability: gripper, duration: 42.0}
  - {name: task_22, position: [934.92, 843.94], capability: camera, duration: 48.0}
  - {name: task_23, position: [452.01, 610.46], capability: camera, duration: 15.0}
  - {name: task_24, position: [452.62, 428.27], capability: camera, duration: 36.0}
  - {name: task_25, position: [447.94, 234.28], capability: camera, duration: 32.0}
  - {name: task_26, position: [891.52, 824.39], capability: gripper, duration: 6.0}
  - {name: task_27, position: [276.06, 114.94], capability: lidar, duration: 43.0}
  - {name: task_28, position: [525.38, 961.09], capability: sonar, duration: 29.0}
  - {name: task_29, position: [795.73, 620.27], capability: camera, duration: 50.0}
  - {name: task_30, position: [991.47, 586.05], capability: sonar, duration: 30.0}
  - {name: task_31, position: [820.71, 625.71], capability: lidar, duration: 22.0}
  - {name: task_32, position: [922.16, 205.6], capability: sonar, duration: 18.0}
  - {name: task_33, position: [328.12, 68.07], capability: lidar, duration: 12.0}
  - {name: task_34, position: [457.71, 921.86], capability: sonar, duration: 7.0}
  - {name: task_35, position: [978.46, 222.51], capability: gripper, duration: 27.0}
  - {name: task_36, position: [215.52, 451.13], capability: gripper, duration: 25.0}
  - {name: task_37, position: [911.97, 596.32], capability: lidar, duration: 36.0}
  - {name: task_38, position: [99.87, 588.01], capability: gripper, duration: 16.0}
  - {name: task_39, position: [686.32, 982.11], capability: gripper, duration: 22.0}
  - {name: task_40, position: [732.77, 372.56], capability: lidar, duration: 43.0}
  - {name: task_41, position: [731.13, 948.55], capability: lidar, duration: 50.0}
  - {name: task_42, position: [662.25, 209.57], capability: gripper, duration: 31.0}
  - {name: task_43, position: [995.11, 798.18], capability: lidar, duration: 34.0}
  - {name: task_44, position: [279.28, 261.05], capability: gripper, duration: 15.0}
  - {name: task_45, position: [181.59, 133.72], capability: camera, duration: 47.0}
  - {name: task_46, position: [392.85, 796.25], capability: lidar, duration: 36.0}
  - {name: task_47, position: [914.39, 536.78], capability: gripper, duration: 39.0}
  - {name: task_48, position: [383.87, 542.52], capability: lidar, duration: 40.0}
  - {name: task_49, position: [28.06, 625.02], capability: gripper, duration: 18.0}
  - {name: task_50, position: [496.66, 670.52], capability: lidar, duration: 46.0}
  - {name: task_51, position: [452.08, 970.18], capability: camera, duration: 32.0}
  - {name: task_52, position: [174.82, 122.98], capability: gripper, duration: 6.0}
  - {name: task_53, position: [562.1, 698.42], capability: lidar, duration: 48.0}
  - {name: task_54, position: [862.87, 972.53], capability: camera, duration: 41.0}
  - {name: task_55, position: [418.03, 932.07], capability: camera, duration: 51.0}
  - {name: task_56, position: [445.47, 151.68], capability: gripper, duration: 5.0}
  - {name: task_57, position: [406.38, 420.51], capability: camera, duration: 18.0}
  - {name: task_58, position: [368.24, 91.49], capability: sonar, duration: 33.0}
  - {name: task_59, position: [563.71, 645.83], capability: sonar, duration: 8.0}
  - {name: task_60, position: [635.26, 450.01], capability: sonar, duration: 44.0}
  - {name: task_61, position: [50.01, 259.83], capability: camera, duration: 13.0}
  - {name: task_62, position: [715.9, 374.48], capability: gripper, duration: 9.0}
  - {name: task_63, position: [885.12, 959.87], capability: sonar, duration: 13.0}
  - {name: task_64, position: [527.95, 442.02], capability: lidar, duration: 6.0}
  - {name: task_65, position: [157.5, 334.68], capability: lidar, duration: 25.0}
  - {name: task_66, position: [345.94, 223.57], capability: gripper, duration: 12.0}
  - {name: task_67, position: [753.74, 973.79], capability: gripper, duration: 9.0}
  - {name: task_68, position: [610.87, 951.61], capability: camera, duration: 17.0}
  - {name: task_69, position: [433.68, 933.11], capability: lidar, duration: 49.0}
  - {name: task_70, position: [909.9, 783.37], capability: lidar, duration: 17.0}
  - {name: task_71, position: [837.02, 401.66], capability: camera, duration: 17.0}
  - {name: task_72, position: [435.08, 352.59], capability: lidar, duration: 60.0}
  - {name: task_73, position: [73.06, 485.59], capability: gripper, duration: 34.0}
  - {name: task_74, position: [867.93, 780.03], capability: camera, duration: 37.0}
  - {name: task_75, position: [505.92, 93.15], capability: lidar, duration: 42.0}
  - {name: task_76, position: [622.27, 712.67], capability: gripper, duration: 34.0}
  - {name: task_77, position: [813.31, 372.59], capability: gripper, duration: 49.0}
  - {name: task_78, position: [922.38, 478.38], capability: gripper, duration: 30.0}
  - {name: task_79, position: [70.63, 73.35], capability: camera, duration: 8.0}
  - {name: task_80, position: [864.48, 182.95], capability: sonar, duration: 34.0}
  - {name: task_81, position: [351.99, 414.29], capability: camera, duration: 26.0}
  - {name: task_82, position: [725.0, 13.6], capability: gripper, duration: 56.0}
  - {name: task_83, position: [515.72, 845.97], capability: camera, duration: 59.0}
  - {name: task_84, position: [430.13, 70.88], capability: camera, duration: 37.0}
  - {name: task_85, position: [766.94, 226.98], capability: gripper, duration: 46.0}
  - {name: task_86, position: [456.77, 313.31], capability: lidar, duration: 11.0}
  - {name: task_87, position: [836.19, 303.37], capability: gripper, duration: 44.0}
  - {name: task_88, position: [494.82, 882.96], capability: sonar, duration: 5.0}
  - {name: task_89, position: [59.44, 710.81], capability: gripper, duration: 55.0}
  - {name: task_90, position: [897.46, 51.27], capability: gripper, duration: 35.0}
  - {name: task_91, position: [196.78, 512.21], capability: camera, duration: 39.0}
  - {name: task_92, position: [470.5, 280.88], capability: sonar, duration: 44.0}
  - {name: task_93, position: [972.37, 252.91], capability: lidar, duration: 13.0}
  - {name: task_94, position: [31.84, 888.65], capability: sonar, duration: 56.0}
  - {name: task_95, position: [287.26, 721.18], capability: sonar, duration: 24.0}
  - {name: task_96, position: [880.5, 552.17], capability: camera, duration: 11.0}
  - {name: task_97, position: [675.7, 185.11], capability: gripper, duration: 30.0}
  - {name: task_98, position: [52.13, 56.75], capability: gripper, duration: 42.0}
  - {name: task_99, position: [748.22, 50.89], capability: lidar, duration: 41.0}
