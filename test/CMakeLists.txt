cmake_minimum_required(VERSION 3.10)
project(glocal_system_tests)

find_package(catkin REQUIRED)
catkin_package()
# The scripts here are rostest nodes and test programs run from the source tree, never installed.
#catkin_lint: ignore uninstalled_script

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # Whole-system runs (problem_1: 10 agents, 50 tasks), each on its own master.
  add_rostest(mission_zero_failures.test)
  foreach(approach glocal planner)
    foreach(failures 1 2 3)
      add_rostest(mission_failures.test ARGS approach:=${approach} failures:=${failures})
    endforeach()
  endforeach()
  # The research settings: approach agents and adaptive, partial and mixed failures.
  foreach(setting agents:full:2 agents:partial:2 glocal:partial:2 planner:partial:2 adaptive:mixed:3)
    string(REPLACE ":" ";" parts ${setting})
    list(GET parts 0 approach)
    list(GET parts 1 kind)
    list(GET parts 2 failures)
    add_rostest(research.test ARGS approach:=${approach} failure_kind:=${kind} failures:=${failures})
  endforeach()
  # The ECTSP extensions (precedence, depots, speeds) through roslaunch, judged from the result file.
  foreach(setting glocal:0 glocal:2 planner:2)
    string(REPLACE ":" ";" parts ${setting})
    list(GET parts 0 approach)
    list(GET parts 1 failures)
    add_rostest(precedence.test ARGS approach:=${approach} failures:=${failures})
  endforeach()
  add_rostest(local_repair.test)
  add_rostest(map.test)
  foreach(approach glocal planner)
    add_rostest(wall_time.test ARGS approach:=${approach})
  endforeach()
  foreach(setting faults replan)
    add_rostest(navigation.test ARGS setting:=${setting})
  endforeach()
  add_rostest(fleet_sim.test)
  add_rostest(first_replies.test)
  add_rostest(planner_fallback.test)
  add_rostest(locks.test)
  add_rostest(planner_requests.test)
  add_rostest(clock_barrier.test)
  add_rostest(relink.test)
  add_rostest(viz.test)
  add_rostest(viz_negotiation.test)
  add_rostest(clock_rate.test)
  # Bad input must end roslaunch with a non-zero exit (plain script: it runs roslaunch itself).
  add_test(NAME glocal_launch_rejects_bad_input
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_launch_errors.py
            ${CMAKE_CURRENT_SOURCE_DIR}/../launch/benchmark.launch)
  # A node started by hand with a bad or missing parameter: FATAL naming it, exit 2; the stall
  # watchdog's exit 3.
  add_test(NAME glocal_node_parameters
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_node_params.py
            ${CATKIN_DEVEL_PREFIX}/lib ${CMAKE_CURRENT_SOURCE_DIR}/../config
            ${CMAKE_CURRENT_SOURCE_DIR}/missions/two_agents.yaml)
  # An agent hanging inside a failure notification cannot stop the stall watchdog.
  add_test(NAME glocal_environment_watchdog
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_environment_watchdog.py
            ${CATKIN_DEVEL_PREFIX}/lib ${CMAKE_CURRENT_SOURCE_DIR}/../config
            ${CMAKE_CURRENT_SOURCE_DIR}/missions/two_agents.yaml)
  # Real faults (docs/faults.md: SIGKILL / SIGSTOP of agents and of the planner in whole runs,
  # one ctest entry per case (each joins its run's master as a listener).
  execute_process(COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_faults.py --list
                  OUTPUT_VARIABLE fault_cases OUTPUT_STRIP_TRAILING_WHITESPACE)
  string(REPLACE "\n" ";" fault_cases "${fault_cases}")
  foreach(case ${fault_cases})
    add_test(NAME glocal_fault_${case}
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_faults.py
              ${CMAKE_CURRENT_SOURCE_DIR}/../launch/benchmark.launch ${case} ${CATKIN_DEVEL_PREFIX}/lib/glocal_sim/glocal_sim)
  endforeach()
  # Seeded mutation fuzzing of the mission, TSPLIB and planner-parameter readers (15 s each),
  # then the CLI on inputs it rejected: message naming the file, exit 2.
  add_test(NAME glocal_fuzz_readers
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_fuzz.py ${CATKIN_DEVEL_PREFIX}/lib
            ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus ${CMAKE_CURRENT_SOURCE_DIR}/missions/two_agents.yaml)
  # A run never outlives its launcher (timeouts, a roslaunch that dies).
  add_test(NAME glocal_launch_cleanup
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_launch_cleanup.py
            ${CMAKE_CURRENT_SOURCE_DIR}/../launch/benchmark.launch)
  # Deterministic re-plan model + same seed = same result file, for both approaches.
  add_test(NAME glocal_runs_are_deterministic
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_determinism.py
            ${CMAKE_CURRENT_SOURCE_DIR}/../launch/benchmark.launch)
  # glocal_sim gives the roslaunch run's result file (deterministic model, every reply awaited).
  add_test(NAME glocal_precedence_sim
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_precedence_sim.py
            ${CATKIN_DEVEL_PREFIX}/lib/glocal_sim/glocal_sim ${CMAKE_CURRENT_SOURCE_DIR}/../config/missions/precedence_1.yaml)
  add_test(NAME glocal_sim_matches_ros
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_sim_matches_ros.py
            ${CMAKE_CURRENT_SOURCE_DIR}/../launch/benchmark.launch ${CATKIN_DEVEL_PREFIX}/lib/glocal_sim/glocal_sim
            ${CMAKE_CURRENT_SOURCE_DIR}/../config/missions)
  # The trust boundary: a seeded rogue node forges inputs on every topic and service during real
  # missions; every forgery refused, no node dies, the result equals glocal_sim's (docs/trust.md).
  add_test(NAME glocal_intruder
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_intruder.py
            ${CMAKE_CURRENT_SOURCE_DIR}/../launch/benchmark.launch ${CATKIN_DEVEL_PREFIX}/lib/glocal_sim/glocal_sim
            ${CMAKE_CURRENT_SOURCE_DIR}/../config/missions)
  set_tests_properties(glocal_intruder PROPERTIES TIMEOUT 900)
  # One mission split across two network namespaces (ssh to the second) = the single-host run.
  # Skipped (77) where namespaces, sshd or paramiko are missing; it says why.
  add_test(NAME glocal_multi_machine COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_multi_machine.py)
  set_tests_properties(glocal_multi_machine PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
  # glocal_sim and glocal_generate: --help, result file, bad input.
  add_test(NAME glocal_tools_cli
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_tools_cli.py
            ${CATKIN_DEVEL_PREFIX}/lib ${CMAKE_CURRENT_SOURCE_DIR}/../config/missions)
  # The mutation check's machinery: manifest anchors, stale mutants refused, bounded selection,
  # the generated sweep's operators (nothing built).
  add_test(NAME glocal_mutation_tools COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_mutation_tools.py)
  # The paper-grid tools: analysis on a fixed CSV, and the runner end to end on a tiny grid.
  add_test(NAME glocal_analysis COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_analysis.py)
  add_test(NAME glocal_paired_stats COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_paired_stats.py)
  # The size study's analysis and the calibrations' reports on synthetic runs worked out by hand.
  add_test(NAME glocal_size_study COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_size_study.py)
  # benchmarks/missions: regenerated from its generator seeds, it is the committed set.
  add_test(NAME glocal_mission_set COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_mission_set.py
           ${CATKIN_DEVEL_PREFIX}/lib)
  add_test(NAME glocal_benchmark_runner COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_runner.py)
  # The timeline figure from a committed result and from the bag of the same run (test/runs/).
  add_test(NAME glocal_plot_run COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_plot_run.py)
  # The install space on its own: configured anew in a temporary prefix, installed, and only its
  # setup.bash sourced to run a mission (roslaunch glocal_bringup benchmark.launch), glocal_plan, glocal_sim.
  add_test(NAME glocal_install_space COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_install_space.py)
  set_tests_properties(glocal_install_space PROPERTIES TIMEOUT 900)
  # The longest entries first when ctest has no timings of its own yet (a fresh clone, as on CI):
  # in declaration order glocal_sim_matches_ros started 81st of 101 and ran on alone at the end.
  # COST is about the seconds each took here, two entries at a time.
  set_tests_properties(glocal_sim_matches_ros PROPERTIES COST 100)
  set_tests_properties(glocal_intruder PROPERTIES COST 65)
  set_tests_properties(glocal_install_space PROPERTIES COST 40)
  foreach(approach glocal planner)
    set_tests_properties(_ctest_glocal_system_tests_rostest_wall_time__approach_${approach}.test PROPERTIES COST 30)
  endforeach()
  # The ROS-free cores: glocal_sim and the other tools and the core libraries load no ROS library.
  add_test(NAME glocal_ros_free COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_ros_free.py
           ${CATKIN_DEVEL_PREFIX}/lib)
  # The manual as a Sphinx site, warnings as errors (broken links between pages fail).
  add_test(NAME glocal_docs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/../scripts/build_docs.sh ${CMAKE_BINARY_DIR}/docs/html)
  # docs/your-own-mission.md, its commands run exactly as written.
  add_test(NAME glocal_your_own_mission COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_your_own_mission.py)
  # clang-format on the C++ lines changed since the last full mutation check (.clang-format).
  add_test(NAME glocal_format COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/../scripts/format_check.sh)
  add_test(NAME glocal_function_lengths COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/../scripts/function_lengths.py
           --max 60 ${CMAKE_CURRENT_SOURCE_DIR}/../src)
  add_test(NAME glocal_node_sizes COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/../scripts/node_sizes.py
           --max 300 ${CMAKE_CURRENT_SOURCE_DIR}/../src)
  # Figures the manual quotes from results/, recomputed from their CSVs.
  add_test(NAME glocal_docs_figures COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_docs_figures.py)
  # The viz node from a bag: replay.launch plays the committed run; the last frame shows its end.
  add_test(NAME glocal_viz_replay
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_viz_replay.py ${CMAKE_CURRENT_SOURCE_DIR}/../launch)
endif()
