mission: instance_6
makespan: 201350.758306121
objective: 251099.84965650344
planner: {population: 500, generations: 477520, seed: 1, wall_time_s: 10.001794611, mode: enhanced}
assignments:
  salesperson_0: [city_196, city_48, city_141]
  salesperson_1: [city_125, city_87, city_107, city_147]
  salesperson_2: [city_38, city_191, city_50, city_157, city_169, city_111, city_41, city_25, city_66, city_104, city_64, city_40, city_11, city_101, city_119, city_76, city_58, city_106, city_54, city_109, city_55, city_93, city_37, city_187, city_26, city_20, city_16, city_115, city_105, city_24, city_121, city_9, city_137, city_138, city_19, city_86, city_133, city_79, city_165, city_13, city_108, city_72, city_53, city_97, city_17, city_36, city_71, city_103, city_83, city_124, city_195, city_63, city_199, city_68, city_132, city_134, city_77, city_10, city_143, city_179, city_21, city_189, city_57, city_185, city_5, city_175, city_142, city_23, city_33, city_81, city_99, city_56, city_30, city_140, city_42, city_62, city_158]
  salesperson_3: [city_69, city_27, city_12, city_4, city_32, city_171, city_61, city_146, city_139, city_168]
  salesperson_4: []
  salesperson_5: [city_144, city_118, city_90, city_152, city_150, city_85, city_122, city_0, city_82, city_59, city_70, city_49, city_94, city_35, city_173, city_128, city_176, city_193, city_166, city_162, city_135, city_194, city_120, city_67, city_84, city_174, city_2, city_28, city_153, city_197, city_160, city_3, city_198, city_44, city_39, city_149, city_18, city_178, city_188, city_123, city_145, city_34, city_117, city_190, city_65, city_170, city_136, city_51, city_161, city_180, city_95, city_98, city_192, city_29, city_186, city_100, city_110, city_31, city_78, city_154, city_88, city_163, city_129, city_6, city_8, city_156, city_92, city_130, city_116, city_91, city_15, city_73, city_52, city_181, city_102, city_45, city_75, city_14, city_1, city_167, city_184, city_131, city_112, city_7, city_113, city_114, city_89, city_151, city_43, city_47, city_60, city_172]
  salesperson_6: [city_46, city_22, city_96, city_74, city_182, city_127, city_155, city_148, city_159, city_126, city_177, city_80, city_164, city_183]
