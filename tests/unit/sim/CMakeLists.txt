add_executable(test_sim test_stage_runner.cpp test_recorders.cpp test_energy_accounting.cpp)
target_include_directories(test_sim PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_sim PRIVATE mhdem_core GTest::gtest_main)
gtest_discover_tests(test_sim)

# Checkpoints and --resume (issue 10).
add_executable(test_checkpoint test_checkpoint.cpp test_checkpoint_file.cpp)
target_include_directories(test_checkpoint PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_checkpoint PRIVATE mhdem_io mhdem_core GTest::gtest_main)
gtest_discover_tests(test_checkpoint)
