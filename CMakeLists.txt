cmake_minimum_required(VERSION 3.25)
project(mhdem VERSION 0.1.0 LANGUAGES C CXX) # C: FindHDF5 probes with a C test

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MHDEM_NATIVE "Tune for this machine (-march=native) instead of x86-64-v3" OFF)
option(MHDEM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(MHDEM_BUILD_TESTS "Build the tests" ON)
option(MHDEM_BUILD_BENCH "Build the benchmarks" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(OpenMP REQUIRED)

# Flags for project code only (no global flags): warnings, architecture, sanitizers.
add_library(mhdem_project_options INTERFACE)
target_compile_features(mhdem_project_options INTERFACE cxx_std_20)
target_compile_options(mhdem_project_options INTERFACE -Wall -Wextra -Werror
  $<$<CONFIG:Release>:-O3> $<$<CONFIG:RelWithDebInfo>:-O3 -fno-omit-frame-pointer>)
if(MHDEM_NATIVE)
  target_compile_options(mhdem_project_options INTERFACE -march=native)
else()
  target_compile_options(mhdem_project_options INTERFACE -march=x86-64-v3)
endif()
if(MHDEM_SANITIZE)
  target_compile_options(mhdem_project_options INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(mhdem_project_options INTERFACE -fsanitize=address,undefined)
endif()

# The code version written into every result: `git describe` at build time.
set(MHDEM_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/mhdem/version.hpp)
add_custom_target(mhdem_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${MHDEM_VERSION_HEADER}
          -P ${CMAKE_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${MHDEM_VERSION_HEADER}
  COMMENT "Recording git describe")

# Options of the two translation units that instantiate the MH bond and the unbonded pair force
# passes, engine/src/contact/{bond,pair}_kernels.cpp (every caller, the unit tests included, runs
# them). GCC 12 vectorises the passes only with all three: gathers (its generic tuning for
# x86-64-v3 never emits them, and the passes read both disks by index), no errno semantics (else
# every sqrt keeps a branch to libm) and no trapping math (else a multiplication under a condition
# is not computed for every lane). Confined to these files: project-wide they changed results
# elsewhere (an elastic packing's energy trace, a 300-disk bonded run's first bond break), while
# here results stay bitwise the same (docs/performance.md, rounds 2b and 3).
set(MHDEM_KERNEL_COMPILE_OPTIONS -fno-math-errno -fno-trapping-math
    -mtune-ctrl=use_gather_2parts,use_gather_4parts,use_gather)
add_subdirectory(engine)
# Optional parts, each added once its directory has a CMakeLists.txt.
foreach(part render tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

if(MHDEM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(MHDEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
