add_executable(test_fluid test_arcsine.cpp test_band_ldlt.cpp test_drag_law.cpp test_disk_rectangle_area.cpp test_grid_solver.cpp)
target_include_directories(test_fluid PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_fluid PRIVATE mhdem_validation_cases mhdem_core GTest::gtest_main)
gtest_discover_tests(test_fluid)
