mission: instance_2
makespan: 70664.0981662862
objective: 91552.44639799312
planner: {population: 500, generations: 2821968, seed: 1, wall_time_s: 10.000123638, mode: enhanced}
assignments:
  salesperson_0: [city_44, city_27, city_18, city_16, city_0, city_43, city_30, city_6, city_46, city_40, city_9, city_34, city_10, city_33, city_20, city_35, city_47, city_38]
  salesperson_1: [city_5, city_7, city_48, city_31, city_28, city_14, city_17, city_49, city_22, city_29, city_36, city_24, city_15, city_11, city_8]
  salesperson_2: [city_25, city_21, city_12, city_37, city_13, city_4, city_3, city_19, city_1, city_45, city_41, city_23, city_2, city_26, city_42, city_39, city_32]
