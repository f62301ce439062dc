mission: instance_4
makespan: 68526.37105149218
objective: 102233.18163807405
planner: {population: 500, generations: 1424848, seed: 1, wall_time_s: 10.000394748, mode: enhanced}
assignments:
  salesperson_0: [city_96, city_58, city_90, city_36, city_39, city_92, city_75, city_66, city_9, city_33, city_25, city_88, city_60, city_67, city_4, city_35, city_34, city_38, city_43, city_85, city_6, city_71]
  salesperson_1: [city_47, city_78, city_73, city_70, city_87, city_84, city_31, city_19, city_29, city_93, city_1, city_11, city_52, city_50, city_64, city_24, city_80, city_40, city_51]
  salesperson_2: [city_61, city_44, city_49, city_62, city_41, city_68, city_82, city_86, city_30, city_2, city_32, city_94, city_21, city_97, city_63, city_89, city_91, city_27]
  salesperson_3: [city_17, city_83, city_95, city_74, city_14, city_18, city_20, city_3, city_48, city_65, city_8, city_22, city_54, city_69, city_16]
  salesperson_4: [city_7, city_12, city_72, city_53, city_56, city_98, city_28, city_23, city_81, city_10, city_0, city_59, city_42, city_57, city_45, city_15, city_79, city_13, city_37, city_46, city_77, city_76, city_99, city_55, city_26, city_5]
