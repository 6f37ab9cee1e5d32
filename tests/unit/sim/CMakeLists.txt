add_executable(test_sim test_stage_runner.cpp)
target_include_directories(test_sim PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_sim PRIVATE mhdem_core GTest::gtest_main)
gtest_discover_tests(test_sim)
