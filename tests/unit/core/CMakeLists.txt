add_executable(test_core test_neighbour_search.cpp test_particle_generator.cpp test_step_pipeline.cpp)
target_include_directories(test_core PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_core PRIVATE mhdem_core GTest::gtest_main)
gtest_discover_tests(test_core)
