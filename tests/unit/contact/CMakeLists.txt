add_executable(test_contact test_unbonded_law.cpp test_pair_forces.cpp test_mh_bond_law.cpp
                            test_strength_bound.cpp test_bond_dashpots.cpp test_bond_pass.cpp)
target_include_directories(test_contact PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_contact PRIVATE mhdem_core GTest::gtest_main)
gtest_discover_tests(test_contact)
