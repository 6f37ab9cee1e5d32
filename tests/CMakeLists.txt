include(GoogleTest)
add_subdirectory(unit)
add_subdirectory(validation)
add_subdirectory(workflow)
