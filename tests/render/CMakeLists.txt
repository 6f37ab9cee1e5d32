# Renderer tests (issue 7). They make their own synthetic result files (make_fixtures.py, h5py on
# Debian's /usr/bin/python3) and run build/bin/mhdem-render with DISPLAY unset, so the renderer
# starts its own private Xvfb (Xvfb -displayfd: concurrent tests never share a display number).
if(NOT TARGET mhdem-render)
  return()
endif()

# Imported targets are directory-scoped: find VTK here too (same components as render/).
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonColor CommonTransforms
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
  IOImage IOXML)

set(RENDER_FIXTURES ${CMAKE_CURRENT_BINARY_DIR}/fixtures)
add_test(NAME render.fixtures
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/make_fixtures.py ${RENDER_FIXTURES})
set_tests_properties(render.fixtures PROPERTIES FIXTURES_SETUP render_files)

add_executable(render_tests render_tests.cpp)
target_link_libraries(render_tests PRIVATE mhdem_render_lib GTest::gtest_main)
vtk_module_autoinit(TARGETS render_tests MODULES ${VTK_LIBRARIES})
target_compile_definitions(render_tests PRIVATE
  MHDEM_RENDER_BIN="$<TARGET_FILE:mhdem-render>"
  MHDEM_RENDER_FIXTURES="${RENDER_FIXTURES}"
  MHDEM_RENDER_GOLDEN="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  MHDEM_RENDER_OUT="${CMAKE_CURRENT_BINARY_DIR}/out")
add_dependencies(render_tests mhdem-render)
gtest_discover_tests(render_tests TEST_PREFIX "render."
  PROPERTIES FIXTURES_REQUIRED render_files TIMEOUT 120)
