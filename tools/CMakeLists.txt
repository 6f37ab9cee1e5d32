# Small command-line tools for the Snakemake workflow (issue 8): they print what the engine's own
# code computes, so that no physics is reimplemented in Python.
#   mhdem-material SCENE.yaml ...      q_max(strain rate, T) of the scene's MH (Eqs. 8-9, §4.2-4.3)
#   mhdem-validate settling|terzaghi   the Fig. 7 verification runs as CSV (physics.md §6.8)
add_executable(mhdem-material mhdem_material.cpp)
target_link_libraries(mhdem-material PRIVATE mhdem_io mhdem_core)

# The Fig. 7 set-ups, one copy for the tool (curves) and tests/validation (assertions).
add_library(mhdem_validation_cases STATIC cases/settling_case.cpp cases/terzaghi_case.cpp)
target_include_directories(mhdem_validation_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mhdem_validation_cases PUBLIC mhdem_core)

add_executable(mhdem-validate mhdem_validate.cpp validate_settling.cpp validate_terzaghi.cpp)
target_link_libraries(mhdem-validate PRIVATE mhdem_validation_cases)
