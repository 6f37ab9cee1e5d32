add_executable(test_contact test_unbonded_law.cpp test_pair_forces.cpp test_mh_bond_law.cpp
                            test_strength_bound.cpp)
target_include_directories(test_contact PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_contact PRIVATE mhdem_core GTest::gtest_main)
# The kernels these tests call are compiled as in the engine (vectorised bond pass).
target_compile_options(test_contact PRIVATE ${MHDEM_KERNEL_COMPILE_OPTIONS})
gtest_discover_tests(test_contact)
