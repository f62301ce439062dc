mission:
  name: problem_103
  v_max: 10.0
  return_to_start: false
capabilities: [camera, gripper, sonar, lidar]
agents:
  - name: agent_0
    position: [346.58, 869.73]
    capabilities: [camera, gripper, sonar]
  - name: agent_1
    position: [449.13, 492.64]
    capabilities: [camera, sonar]
  - name: agent_2
    position: [307.33, 662.32]
    capabilities: [gripper, sonar]
  - name: agent_3
    position: [31.24, 156.97]
    capabilities: [camera, gripper, sonar]
  - name: agent_4
    position: [505.15, 123.53]
    capabilities: [camera, lidar]
  - name: agent_5
    position: [278.24, 611.73]
    capabilities: [gripper, sonar, lidar]
  - name: agent_6
    position: [771.6, 787.03]
    capabilities: [sonar, lidar]
  - name: agent_7
    position: [630.73, 894.16]
    capabilities: [camera, sonar, lidar]
  - name: agent_8
    position: [619.25, 198.0]
    capabilities: [camera, sonar]
  - name: agent_9
    position: [929.79, 81.54]
    capabilities: [gripper]
tasks:
  - {name: task_0, position: [201.51, 851.24], capability: sonar, duration: 38.0}
  - {name: task_1, position: [59.3, 597.47], capability: lidar, duration: 48.0}
  - {name: task_2, position: [818.53, 262.19], capability: gripper, duration: 16.0}
  - {name: task_3, position: [533.68, 849.65], capability: sonar, duration: 47.0}
  - {name: task_4, position: [978.87, 226.46], capability: lidar, duration: 45.0}
  - {name: task_5, position: [460.19, 904.39], capability: camera, duration: 42.0}
  - {name: task_6, position: [299.26, 941.81], capability: sonar, duration: 24.0}
  - {name: task_7, position: [478.24, 785.7], capability: sonar, duration: 55.0}
  - {name: task_8, position: [506.82, 288.44], capability: sonar, duration: 59.0}
  - {name: task_9, position: [965.07, 308.88], capability: sonar, duration: 38.0}
  - {name: task_10, position: [324.01, 878.08], capability: lidar, duration: 12.0}
  - {name: task_11, position: [707.56, 371.69], capability: gripper, duration: 45.0}
  - {name: task_12, position: [16.29, 917.51], capability: gripper, duration: 49.0}
  - {name: task_13, position: [727.56, 289.35], capability: sonar, duration: 46.0}
  - {name: task_14, position: [474.86, 568.4], capability: camera, duration: 38.0}
  - {name: task_15, position: [442.22, 103.54], capability: gripper, duration: 53.0}
  - {name: task_16, position: [498.93, 811.78], capability: gripper, duration: 26.0}
  - {name: task_17, position: [447.75, 197.3], capability: camera, duration: 32.0}
  - {name: task_18, position: [836.42, 494.77], capability: sonar, duration: 14.0}
  - {name: task_19, position: [408.71, 546.79], capability: lidar, duration: 44.0}
  - {name: task_20, position: [824.99, 426.38], capability: sonar, duration: 49.0}
  - {name: task_21, position: [602.51, 969.07], capability: gripper, duration: 43.0}
  - {name: task_22, position: [507.03, 134.26], capability: sonar, duration: 56.0}
  - {name: task_23, position: [645.33, 180.18], capability: camera, duration: 58.0}
  - {name: task_24, position: [389.71, 842.56], capability: lidar, duration: 20.0}
  - {name: task_25, position: [542.99, 885.06], capability: gripper, duration: 60.0}
  - {name: task_26, position: [679.53, 423.57], capability: sonar, duration: 39.0}
  - {name: task_27, position: [124.08, 976.05], capability: camera, duration: 25.0}
  - {name: task_28, position: [773.18, 569.97], capability: gripper, duration: 37.0}
  - {name: task_29, position: [140.28, 891.49], capability: sonar, duration: 21.0}
  - {name: task_30, position: [564.84, 710.68], capability: gripper, duration: 41.0}
  - {name: task_31, position: [664.83, 61.34], capability: lidar, duration: 26.0}
  - {name: task_32, position: [299.66, 686.73], capability: camera, duration: 41.0}
  - {name: task_33, position: [826.33, 315.33], capability: sonar, duration: 15.0}
  - {name: task_34, position: [144.89, 514.82], capability: camera, duration: 18.0}
  - {name: task_35, position: [590.32, 853.22], capability: gripper, duration: 27.0}
  - {name: task_36, position: [28.5, 131.57], capability: lidar, duration: 30.0}
  - {name: task_37, position: [276.29, 359.73], capability: sonar, duration: 57.0}
  - {name: task_38, position: [836.18, 195.45], capability: sonar, duration: 24.0}
  - {name: task_39, position: [116.3, 90.29], capability: sonar, duration: 29.0}
  - {name: task_40, position: [579.29, 862.92], capability: gripper, duration: 59.0}
  - {name: task_41, position: [915.84, 386.56], capability: gripper, duration: 20.0}
  - {name: task_42, position: [652.8, 538.04], capability: gripper, duration: 24.0}
  - {name: task_43, position: [27.35, 121.03], capability: lidar, duration: 20.0}
  - {name: task_44, position: [991.3, 766.13], capability: sonar, duration: 31.0}
  - {name: task_45, position: [504.85, 42.99], capability: gripper, duration: 14.0}
  - {name: task_46, position: [386.24, 38.58], capability: camera, duration: 57.0}
  - {name: task_47, position: [906.91, 71.94], capability: lidar, duration: 51.0}
  - {name: task_48, position: [459.18, 292.2], capability: lidar, duration: 19.0}
  - {name: task_49, position: [959.06, 183.53], capability: sonar, duration: 10.0}
