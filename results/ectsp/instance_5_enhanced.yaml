mission: instance_5
makespan: 75713.66393348787
objective: 118593.28199600083
planner: {population: 500, generations: 711888, seed: 1, wall_time_s: 10.000884247, mode: enhanced}
assignments:
  salesperson_0: [city_95, city_2, city_37, city_119, city_148, city_35, city_116, city_128, city_47, city_64, city_144, city_110, city_133, city_113, city_40, city_27, city_67, city_10, city_60, city_145, city_17, city_56, city_92, city_137, city_100, city_28, city_89]
  salesperson_1: [city_126, city_90, city_121, city_5, city_117, city_48, city_4, city_136, city_140, city_1, city_22, city_122, city_99, city_104, city_69, city_46, city_52, city_129, city_114, city_77, city_30, city_31]
  salesperson_2: [city_51, city_142, city_21, city_15, city_94, city_42, city_24, city_55, city_36, city_25, city_101, city_38, city_34, city_18, city_50]
  salesperson_3: [city_127, city_62, city_68, city_63, city_72, city_108, city_74, city_13, city_32, city_53, city_79, city_9, city_45, city_59, city_87, city_49, city_61, city_124, city_41, city_6, city_141, city_75, city_97, city_70]
  salesperson_4: [city_146, city_85, city_112, city_81, city_44, city_3, city_107, city_135, city_26, city_73, city_103, city_125, city_134, city_12, city_91, city_16, city_88, city_43, city_71, city_78, city_93, city_120, city_20, city_23, city_54, city_115, city_84, city_11, city_19, city_109, city_86]
  salesperson_5: [city_123, city_14, city_138, city_106, city_39, city_118, city_58, city_83, city_98, city_111, city_130, city_0, city_29, city_147, city_139, city_96, city_82, city_131, city_33, city_132, city_105, city_7, city_143, city_66, city_57, city_8, city_76, city_102, city_65, city_80, city_149]
