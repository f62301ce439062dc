rule: the GA's integer mutation draw is chance(mutation_probability) on every draw
tests:
- _ctest_glocal_planner_gtest_glocal_planner_test
edits:
- file: src/glocal_core/include/glocal_core/rng.h
  anchor: |2
      static std::uint64_t threshold53(double p) { return static_cast<std::uint64_t>(std::ceil(std::ldexp(p, 53))); }
  replacement: |2
      static std::uint64_t threshold53(double p) { return static_cast<std::uint64_t>(std::ldexp(p, 53)); }
