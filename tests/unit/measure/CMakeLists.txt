add_executable(test_measure test_loops.cpp test_cycle_energy.cpp test_fabric.cpp test_apr.cpp test_bond_rates.cpp)
target_include_directories(test_measure PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_measure PRIVATE mhdem_core GTest::gtest_main)
gtest_discover_tests(test_measure)
