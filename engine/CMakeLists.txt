# Public headers (plain structs, no dependencies).
add_library(mhdem_headers INTERFACE)
target_include_directories(mhdem_headers INTERFACE include src)
target_link_libraries(mhdem_headers INTERFACE mhdem_project_options)

# Engine core: knows no YAML, HDF5 or VTK.
add_library(mhdem_core STATIC
  src/core/cell_grid.cpp
  src/core/particle_generator.cpp
  src/core/particle_checks.cpp
  src/core/timestep.cpp
  src/core/thread_team.cpp
  src/contact/contact_store.cpp
  src/contact/restitution.cpp
  src/scene/step_pipeline.cpp
  src/sim/simulation.cpp
  src/sim/scene_contact_parameters.cpp
  src/sim/progress.cpp
  src/sim/pore_fluid_coupling.cpp
  src/sim/stage_runner.cpp
  src/sim/checkpoint_state.cpp
  src/measure/loops.cpp
  src/measure/cycle_energy.cpp
  src/measure/contact_stress.cpp
  src/measure/fabric.cpp
  src/measure/force_chains.cpp
  src/measure/apr.cpp
  src/measure/bond_rates.cpp
  src/measure/saturation.cpp
  src/measure/recorders.cpp
  src/protocol/ucm_generator.cpp
  src/protocol/bond_activation.cpp
  src/protocol/stable_step.cpp
  src/contact/bond_store.cpp
  src/contact/contact_modes.cpp
  src/contact/bond_kernels.cpp
  src/contact/bonded_pair_kernels.cpp
  src/contact/pair_kernels.cpp
  src/material/mh_modulus.cpp
  src/material/mh_strength.cpp
  src/material/bond_geometry.cpp
  src/material/bond_resistance.cpp
  src/material/mh_saturation.cpp
  src/material/seawater_eos.cpp
  src/fluid/drag_law.cpp
  src/fluid/disk_rectangle_area.cpp
  src/fluid/band_ldlt.cpp
  src/fluid/grid_solver.cpp
  src/fluid/lumped_undrained.cpp
  src/fluid/boundary_pressure.cpp
)
target_link_libraries(mhdem_core PUBLIC mhdem_headers OpenMP::OpenMP_CXX Eigen3::Eigen)
# The bond and pair force passes are instantiated here only (MHDEM_KERNEL_COMPILE_OPTIONS:
# top-level CMakeLists).
set_source_files_properties(src/contact/bond_kernels.cpp
  PROPERTIES COMPILE_OPTIONS
  "${MHDEM_KERNEL_COMPILE_OPTIONS}")
# The vectorised pair law's two passes (pair_kernels.cpp: unbonded pairs; bonded_pair_kernels.cpp:
# bonded pairs), each with GCC's vectorisation report, read by the test pair_pass_vectorised:
# every instantiation's loop must be vectorised (an innocuous rewrite once left the 8 energy ones
# scalar and cyclic runs 1.3-1.6x slower, docs/performance.md round 9). GCC appends to the
# report at each compile of the file; no extra build step. REPORT_VAR names the report's path.
function(mhdem_vectorised_kernels source report_var)
  get_filename_component(stem ${source} NAME_WE)
  set(report ${CMAKE_BINARY_DIR}/${stem}_vectorised.txt)
  set(${report_var} ${report} CACHE INTERNAL "GCC -fopt-info report of ${stem}.cpp")
  set(options ${MHDEM_KERNEL_COMPILE_OPTIONS})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    list(APPEND options -fopt-info-vec-optimized-missed=${report})
  endif()
  set_source_files_properties(${source} PROPERTIES COMPILE_OPTIONS "${options}")
endfunction()
mhdem_vectorised_kernels(src/contact/pair_kernels.cpp MHDEM_PAIR_VECTOR_REPORT)
mhdem_vectorised_kernels(src/contact/bonded_pair_kernels.cpp MHDEM_BONDED_VECTOR_REPORT)

# Edges: YAML scenes, CSV particles, HDF5 results.
add_library(mhdem_io STATIC
  src/io/number_text.cpp
  src/io/scene_yaml.cpp
  src/io/particle_csv.cpp
  src/io/hdf5_error.cpp
  src/io/hdf5_writer.cpp
  src/io/hdf5_reader.cpp
  src/io/result_info.cpp
  src/io/checkpoint.cpp
)
target_link_libraries(mhdem_io PUBLIC mhdem_headers yaml-cpp hdf5::hdf5_cpp hdf5::hdf5)

add_executable(mhdem apps/mhdem.cpp apps/scene_setup.cpp apps/build_identity.cpp)
target_link_libraries(mhdem PRIVATE mhdem_io mhdem_core)
target_include_directories(mhdem PRIVATE ${CMAKE_BINARY_DIR}/generated)
add_dependencies(mhdem mhdem_version)
