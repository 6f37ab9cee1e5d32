add_executable(test_sim test_stage_runner.cpp test_recorders.cpp test_energy_accounting.cpp
  test_cyclic_progress.cpp test_step_timings.cpp test_progress.cpp)
target_include_directories(test_sim PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_sim PRIVATE mhdem_core GTest::gtest_main)
gtest_discover_tests(test_sim)

# Checkpoints and --resume (issue 10).
add_executable(test_checkpoint test_checkpoint.cpp test_checkpoint_file.cpp)
target_include_directories(test_checkpoint PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_checkpoint PRIVATE mhdem_io mhdem_core GTest::gtest_main)
gtest_discover_tests(test_checkpoint)

# `mhdem run --timings` (issue 9): a small bonded cyclic scene with the gridded pore fluid, run with
# and without timings; the two results are bitwise identical and every part of the step is timed.
set(timings_scene ${PROJECT_SOURCE_DIR}/tests/unit/io/recorders_scene.yaml)
set(timings_sets --set "effects=[contacts, rolling_resistance, viscous_damping, bonds, pore_fluid]"
    --set fluid.mode=grid --set fluid.grid.cells.x=4 --set fluid.grid.cells.y=8)
foreach(variant with without)
  set(flag)
  if(variant STREQUAL with)
    set(flag --timings)
  endif()
  add_test(NAME cli_timings_run_${variant}
    COMMAND $<TARGET_FILE:mhdem> run ${timings_scene} -o ${CMAKE_CURRENT_BINARY_DIR}/timings_${variant}.h5
            --quiet ${flag} ${timings_sets})
  set_tests_properties(cli_timings_run_${variant} PROPERTIES FIXTURES_SETUP timings_h5 TIMEOUT 600)
endforeach()
add_test(NAME cli_timings_attribution
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_timings.py
          ${CMAKE_CURRENT_BINARY_DIR}/timings_with.h5 ${CMAKE_CURRENT_BINARY_DIR}/timings_without.h5
          neighbours contacts bonds fluid integration recorders output)
set_tests_properties(cli_timings_attribution PROPERTIES FIXTURES_REQUIRED timings_h5)

# `mhdem bench --timings`: the bench's one line first (what scripts/bench reads), then the same
# table of parts as `mhdem run --timings`, for the steps it timed.
add_test(NAME cli_bench_timings
  COMMAND $<TARGET_FILE:mhdem> bench ${timings_scene} --steps 50 --timings ${timings_sets})
set_tests_properties(cli_bench_timings PROPERTIES TIMEOUT 300
  PASS_REGULAR_EXPRESSION "^name=[^\n]* particle_steps_per_s=[^\n]*\ntimings: 50 steps[^\n]*\n  neighbours[^\n]*\n  contacts[^\n]*\n  bonds[^\n]*\n  fluid [^\n]*\n  integration[^\n]*\n.*\\(total\\)")
