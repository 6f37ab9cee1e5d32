add_executable(test_core test_neighbour_search.cpp test_particle_generator.cpp test_step_pipeline.cpp
  test_stable_step.cpp test_thread_team.cpp)
target_include_directories(test_core PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_core PRIVATE mhdem_core GTest::gtest_main)
# Passive OpenMP waits: spinning threads on a loaded 2-core machine make the step tests 200x slower.
gtest_discover_tests(test_core PROPERTIES ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
