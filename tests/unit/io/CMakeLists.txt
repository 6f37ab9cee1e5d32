# Two halves, owned separately: the YAML/CSV loaders and the HDF5 results.
include(${CMAKE_CURRENT_SOURCE_DIR}/yaml.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/hdf5.cmake)
