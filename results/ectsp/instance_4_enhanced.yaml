mission: instance_4
makespan: 69468.90963048095
objective: 103911.51156192533
planner: {population: 500, generations: 2334688, seed: 1, wall_time_s: 10.000468239, mode: enhanced}
assignments:
  salesperson_0: [city_54, city_31, city_19, city_29, city_95, city_18, city_20, city_3, city_9, city_33, city_25, city_88, city_60, city_67, city_4, city_35, city_38, city_34, city_6, city_71]
  salesperson_1: [city_78, city_47, city_11, city_52, city_50, city_64, city_24, city_40, city_80, city_37, city_96, city_58, city_90, city_36, city_75, city_39, city_65, city_1, city_93, city_84, city_87, city_70, city_73]
  salesperson_2: [city_61, city_44, city_49, city_62, city_41, city_68, city_82, city_86, city_30, city_2, city_32, city_94, city_21, city_97, city_63, city_89, city_91, city_27]
  salesperson_3: [city_22, city_74, city_14, city_8, city_92, city_66, city_48, city_43, city_85, city_51, city_15, city_45, city_57, city_42, city_0, city_10, city_69, city_16]
  salesperson_4: [city_7, city_83, city_17, city_12, city_72, city_53, city_56, city_98, city_28, city_23, city_81, city_59, city_79, city_13, city_46, city_77, city_76, city_99, city_55, city_26, city_5]
