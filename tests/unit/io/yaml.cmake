# YAML scene and particle CSV loaders (engine/src/io/scene_yaml.cpp, particle_csv.cpp).

add_executable(test_io_yaml
  ${CMAKE_CURRENT_SOURCE_DIR}/test_scene_yaml.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_particle_csv.cpp
)
target_link_libraries(test_io_yaml PRIVATE mhdem_io GTest::gtest_main)
target_include_directories(test_io_yaml PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(test_io_yaml PRIVATE
  MHDEM_IO_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(test_io_yaml TEST_PREFIX "io_yaml." DISCOVERY_TIMEOUT 30)

# Each scene of a folder must make `mhdem check` exit with code 2 and name the key path given in
# the file's first line, "# expect: key.path". Adding a case is adding a file (CONFIGURE_DEPENDS).
function(mhdem_expect_exit2_scenes folder prefix)
  file(GLOB _scenes CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.yaml)
  foreach(_scene IN LISTS _scenes)
    get_filename_component(_stem ${_scene} NAME_WE)
    file(STRINGS ${_scene} _first LIMIT_COUNT 1)
    if(NOT _first MATCHES "^# expect: (.+)$")
      message(FATAL_ERROR "${_scene}: the first line must be '# expect: key.path'")
    endif()
    add_test(NAME ${prefix}_${_stem}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit2.sh "${CMAKE_MATCH_1}"
              $<TARGET_FILE:mhdem> check ${_scene})
  endforeach()
endfunction()
# bad_scenes/: refused by io::load_scene itself (test_io_yaml also loads each one).
mhdem_expect_exit2_scenes(bad_scenes cli_bad_scene)
# bad_runs/: scenes that load but cannot be run, found once the run is prepared (the time-step
# guards of protocol/stable_step.hpp need the particles).
mhdem_expect_exit2_scenes(bad_runs cli_bad_run)
