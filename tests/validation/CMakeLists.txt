add_executable(test_validation test_restitution.cpp test_energy_conservation.cpp test_undrained_lumped.cpp
  test_settling.cpp test_terzaghi.cpp test_energy_dissipation.cpp)
target_include_directories(test_validation PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_validation PRIVATE mhdem_core GTest::gtest_main)
gtest_discover_tests(test_validation PROPERTIES LABELS validation)
