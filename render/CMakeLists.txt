# mhdem-render: off-screen VTK renderer of mhdem result files (issue 7). Reads only the HDF5 schema
# (docs/output-schema.md, /work/notes/schema_v2.md) with its own small HDF5 C reader.

find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonColor CommonTransforms
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
  IOImage IOXML)
find_package(X11 REQUIRED)

# Configure-time check of VTK's OpenGL back ends: with OSMesa or EGL VTK renders off-screen without
# an X server; Debian's 9.1 is GLX-only, so mhdem-render starts a private Xvfb when DISPLAY is unset.
include(CheckSymbolExists)
find_file(MHDEM_VTK_GL_CONFIG vtkRenderingOpenGLConfigure.h
  PATHS /usr/include/vtk-${VTK_MAJOR_VERSION}.${VTK_MINOR_VERSION}
        ${VTK_PREFIX_PATH}/include/vtk-${VTK_MAJOR_VERSION}.${VTK_MINOR_VERSION} NO_DEFAULT_PATH)
set(MHDEM_VTK_OFFSCREEN OFF)
if(MHDEM_VTK_GL_CONFIG)
  get_filename_component(_vtk_inc ${MHDEM_VTK_GL_CONFIG} DIRECTORY)
  set(CMAKE_REQUIRED_INCLUDES ${_vtk_inc})
  check_symbol_exists(VTK_OPENGL_HAS_OSMESA vtkRenderingOpenGLConfigure.h MHDEM_VTK_HAS_OSMESA)
  check_symbol_exists(VTK_OPENGL_HAS_EGL vtkRenderingOpenGLConfigure.h MHDEM_VTK_HAS_EGL)
  unset(CMAKE_REQUIRED_INCLUDES)
  if(MHDEM_VTK_HAS_OSMESA OR MHDEM_VTK_HAS_EGL)
    set(MHDEM_VTK_OFFSCREEN ON)
  endif()
endif()
message(STATUS "mhdem-render: VTK off-screen back end (OSMesa/EGL): ${MHDEM_VTK_OFFSCREEN}"
               " (OFF: a private Xvfb is started when DISPLAY is unset)")

# Everything but main(): also linked by the tests (pure functions, HDF5 reading, Xvfb handling).
add_library(mhdem_render_lib STATIC
  src/h5read.cpp
  src/result.cpp
  src/analysis.cpp
  src/headless.cpp
  src/draw.cpp
  src/commands.cpp
  src/export_vtk.cpp
)
target_include_directories(mhdem_render_lib PUBLIC src)
target_link_libraries(mhdem_render_lib PUBLIC mhdem_project_options ${VTK_LIBRARIES} hdf5::hdf5
                      X11::X11)
target_compile_definitions(mhdem_render_lib PUBLIC
  MHDEM_VTK_OFFSCREEN=$<BOOL:${MHDEM_VTK_OFFSCREEN}>)

add_executable(mhdem-render src/main.cpp)
target_link_libraries(mhdem-render PRIVATE mhdem_render_lib)
vtk_module_autoinit(TARGETS mhdem_render_lib mhdem-render MODULES ${VTK_LIBRARIES})
