# Only declared effects run (issue 10): scene::build_pipeline and the state a Simulation allocates.
add_executable(test_scene test_build_pipeline.cpp)
target_include_directories(test_scene PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_scene PRIVATE mhdem_core mhdem_io GTest::gtest_main)
target_compile_definitions(test_scene PRIVATE MHDEM_SCENE_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(test_scene TEST_PREFIX "scene.")
