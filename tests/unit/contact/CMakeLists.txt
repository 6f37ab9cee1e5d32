add_executable(test_contact test_unbonded_law.cpp test_pair_forces.cpp test_mh_bond_law.cpp
                            test_contact_store.cpp test_bond_store.cpp
                            test_strength_bound.cpp test_bond_dashpots.cpp test_bond_pass.cpp)
target_include_directories(test_contact PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_contact PRIVATE mhdem_core GTest::gtest_main)
gtest_discover_tests(test_contact)
# The compiler's reports of pair_kernels.cpp and bonded_pair_kernels.cpp (GCC, optimised
# builds): see the script.
# Not with the sanitizers, whose checks keep loops scalar.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$"
   AND NOT MHDEM_SANITIZE)
  add_test(NAME pair_pass_vectorised
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_pair_pass_vectorised.py
            ${PROJECT_SOURCE_DIR}/engine/src/contact/pair_forces.hpp
            ${MHDEM_PAIR_VECTOR_REPORT}
            ${CMAKE_BINARY_DIR}/engine/CMakeFiles/mhdem_core.dir/src/contact/pair_kernels.cpp.o
            ${PROJECT_SOURCE_DIR}/engine/src/contact/pair_kernels.cpp
            "template void pair_forces<" 16
            ${MHDEM_BONDED_VECTOR_REPORT}
            ${CMAKE_BINARY_DIR}/engine/CMakeFiles/mhdem_core.dir/src/contact/bonded_pair_kernels.cpp.o
            ${PROJECT_SOURCE_DIR}/engine/src/contact/bonded_pair_kernels.cpp
            "template void bonded_pair_forces<" 8)
endif()
