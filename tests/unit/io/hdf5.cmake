# HDF5 results: writer/reader round trip, atomicity, errors; and a fixture file read by h5py and
# by `mhdem info`.
add_executable(test_io_hdf5 ${CMAKE_CURRENT_SOURCE_DIR}/test_hdf5_roundtrip.cpp)
target_link_libraries(test_io_hdf5 PRIVATE mhdem_io GTest::gtest_main)
gtest_discover_tests(test_io_hdf5)

# A deterministic result file whose contents check_h5py.py knows.
add_executable(write_fixture_result ${CMAKE_CURRENT_SOURCE_DIR}/write_fixture_result.cpp)
target_link_libraries(write_fixture_result PRIVATE mhdem_io)

set(MHDEM_H5_FIXTURE ${CMAKE_CURRENT_BINARY_DIR}/fixture.h5)
add_test(NAME hdf5_fixture_write COMMAND write_fixture_result ${MHDEM_H5_FIXTURE})
set_tests_properties(hdf5_fixture_write PROPERTIES FIXTURES_SETUP h5fixture)

add_test(NAME hdf5_read_by_h5py
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_h5py.py ${MHDEM_H5_FIXTURE})
set_tests_properties(hdf5_read_by_h5py PROPERTIES FIXTURES_REQUIRED h5fixture)

# Needs the CLI's `info` subcommand (prints io::describe_result). One regex spanning a series line
# and a snapshot line (CMake's `.` also matches newlines).
add_test(NAME cli_info_fixture COMMAND $<TARGET_FILE:mhdem> info ${MHDEM_H5_FIXTURE})
set_tests_properties(cli_info_fixture PROPERTIES FIXTURES_REQUIRED h5fixture
  PASS_REGULAR_EXPRESSION "wall_force_top +\\[N\\] +1500 rows.*\n +1 +label end:compress +stage compress +time 1\\.5 s +step 1500 +3 particles +2 contacts")
# The fixture's /cycles table and /summary keys in `mhdem info`.
add_test(NAME cli_info_fixture_tables COMMAND $<TARGET_FILE:mhdem> info ${MHDEM_H5_FIXTURE})
set_tests_properties(cli_info_fixture_tables PROPERTIES FIXTURES_REQUIRED h5fixture
  PASS_REGULAR_EXPRESSION "tables: 1\n  cycles: 3 rows, 10 columns\n    cycle +\\[1\\] +cycle number\n.*    end_time +\\[s\\] +cycle end\n.*summary: 4 values.*  q_f +60000\\.5\n  q_f_strain +0\\.0125")

# Issue 6 end-to-end: a small bonded cyclic scene with every recorder; its result holds the named
# snapshots O, A, B, C, D and every recorder dataset (checked by h5py), listed by `mhdem info`.
set(MHDEM_RECORDERS_H5 ${CMAKE_CURRENT_BINARY_DIR}/recorders_e2e.h5)
add_test(NAME cli_recorders_run
  COMMAND $<TARGET_FILE:mhdem> run ${CMAKE_CURRENT_SOURCE_DIR}/recorders_scene.yaml
          -o ${MHDEM_RECORDERS_H5} --quiet)
set_tests_properties(cli_recorders_run PROPERTIES FIXTURES_SETUP recorders_h5 TIMEOUT 1200)
add_test(NAME cli_recorders_datasets
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_recorders.py ${MHDEM_RECORDERS_H5})
set_tests_properties(cli_recorders_datasets PROPERTIES FIXTURES_REQUIRED recorders_h5)
add_test(NAME cli_recorders_info COMMAND $<TARGET_FILE:mhdem> info ${MHDEM_RECORDERS_H5})
set_tests_properties(cli_recorders_info PROPERTIES FIXTURES_REQUIRED recorders_h5
  PASS_REGULAR_EXPRESSION "recorders: force_chains \\([0-9]+ snapshots\\), fabric .*apr .*bond_rates .*saturation .*energy")
