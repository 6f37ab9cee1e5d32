# End-to-end: the demo scene through the CLI, its HDF5 read back by mhdem info and by h5py.
set(demo_out ${CMAKE_CURRENT_BINARY_DIR}/demo_compress.h5)
add_test(NAME scene_demo_compress_runs
  COMMAND $<TARGET_FILE:mhdem> run ${PROJECT_SOURCE_DIR}/configs/scenes/demo_compress.yaml -o ${demo_out} --quiet)
set_tests_properties(scene_demo_compress_runs PROPERTIES FIXTURES_SETUP demo_result TIMEOUT 600)
add_test(NAME scene_demo_compress_info COMMAND $<TARGET_FILE:mhdem> info ${demo_out})
set_tests_properties(scene_demo_compress_info PROPERTIES FIXTURES_REQUIRED demo_result
  PASS_REGULAR_EXPRESSION "porosity")
add_test(NAME scene_demo_compress_result
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_demo_result.py ${demo_out})
set_tests_properties(scene_demo_compress_result PROPERTIES FIXTURES_REQUIRED demo_result)

# A scene whose particles come from the demo's last snapshot (file resolved next to the scene).
configure_file(reload_snapshot.yaml ${CMAKE_CURRENT_BINARY_DIR}/reload_snapshot.yaml COPYONLY)
add_test(NAME scene_reload_snapshot_runs
  COMMAND $<TARGET_FILE:mhdem> run ${CMAKE_CURRENT_BINARY_DIR}/reload_snapshot.yaml
          -o ${CMAKE_CURRENT_BINARY_DIR}/reload_snapshot.h5 --quiet)
set_tests_properties(scene_reload_snapshot_runs PROPERTIES FIXTURES_REQUIRED demo_result)
add_test(NAME scene_reload_snapshot_info COMMAND $<TARGET_FILE:mhdem> info ${CMAKE_CURRENT_BINARY_DIR}/reload_snapshot.h5)
set_tests_properties(scene_reload_snapshot_info PROPERTIES DEPENDS scene_reload_snapshot_runs
  PASS_REGULAR_EXPRESSION "1000 particles")

# The protocol example scenes (issue 3): each runs to its end and its HDF5 holds the
# macroscopic series, the monotonic peak and the cycle table.
foreach(example specimen_consolidate monotonic_dry cyclic_dry)
  add_test(NAME example_${example}
    COMMAND $<TARGET_FILE:mhdem> run ${PROJECT_SOURCE_DIR}/configs/scenes/${example}.yaml
            -o ${CMAKE_CURRENT_BINARY_DIR}/${example}.h5 --quiet)
  set_tests_properties(example_${example} PROPERTIES FIXTURES_SETUP example_${example} TIMEOUT 1200
    LABELS protocol)
  add_test(NAME example_${example}_result
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_example_result.py ${example}
            ${CMAKE_CURRENT_BINARY_DIR}/${example}.h5)
  set_tests_properties(example_${example}_result PROPERTIES FIXTURES_REQUIRED example_${example})
endforeach()

# q_f of a monotonic result drives the amplitude of a later cyclic scene (q_f_from).
add_test(NAME example_cyclic_from_qf
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cyclic_from_qf.py $<TARGET_FILE:mhdem>
          ${CMAKE_CURRENT_BINARY_DIR}/specimen_consolidate.h5 ${CMAKE_CURRENT_BINARY_DIR}/monotonic_dry.h5
          ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(example_cyclic_from_qf PROPERTIES
  FIXTURES_REQUIRED "example_specimen_consolidate;example_monotonic_dry" TIMEOUT 900 LABELS protocol)

# Undrained cyclic tests (issue 5): sand liquefies with ratcheting pore pressure, grid and lumped
# modes agree, fluid mass is conserved, MHBS at the same amplitude does not liquefy.
add_test(NAME undrained_cyclic
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/undrained_cyclic.py $<TARGET_FILE:mhdem>
          ${CMAKE_CURRENT_BINARY_DIR}/undrained_cyclic)
set_tests_properties(undrained_cyclic PROPERTIES TIMEOUT 2400 LABELS protocol)

# The Snakemake workflow (issue 8). Lint and the paper profile's dry run are quick and run with
# every ctest. The smoke profile (every figure and table, ~10 min on 2 cores) and the checks of
# its outputs carry the label workflow_smoke: scripts/test runs them after the other tests,
#   ctest --test-dir build -L workflow_smoke --output-on-failure
# (and the main ctest call excludes them with -LE workflow_smoke).
add_test(NAME workflow_lint
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_workflow.py lint ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(workflow_lint PROPERTIES LABELS workflow TIMEOUT 300)
add_test(NAME workflow_paper_dry_run
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_workflow.py dryrun ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} paper)
set_tests_properties(workflow_paper_dry_run PROPERTIES LABELS workflow TIMEOUT 300)
# A test that builds one Snakemake target of the smoke profile (long: label workflow_smoke).
function(add_smoke_target_test name target)
  add_test(NAME ${name}
    COMMAND /usr/bin/snakemake ${target} --cores 2 --keep-going --rerun-incomplete
            --config profile=smoke build_dir=${CMAKE_BINARY_DIR}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS workflow_smoke TIMEOUT 2700 RUN_SERIAL TRUE
    ${ARGN})
endfunction()
add_smoke_target_test(workflow_smoke_run all FIXTURES_SETUP workflow_smoke)
add_test(NAME workflow_smoke_outputs
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_workflow.py outputs ${PROJECT_SOURCE_DIR} smoke)
set_tests_properties(workflow_smoke_outputs PROPERTIES LABELS workflow_smoke TIMEOUT 300
  FIXTURES_REQUIRED workflow_smoke)

# The accuracy_cost sweep (issue 9): the trend check on synthetic tables and the paper profile's
# dry run listing every run (quick), and the smoke variant (two or three values per knob and 8
# chaos-floor runs: 18 runs of 300-600 disks) runs after the smoke profile, whose specimen and
# base-case monotonic test it shares; its CSV and figure are then checked, with the monotone
# error trends.
add_test(NAME workflow_accuracy_trend_check
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_check_accuracy.py)
set_tests_properties(workflow_accuracy_trend_check PROPERTIES LABELS workflow TIMEOUT 60)
add_test(NAME workflow_accuracy_paper_dry_run
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_accuracy.py dryrun ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} paper)
set_tests_properties(workflow_accuracy_paper_dry_run PROPERTIES LABELS workflow TIMEOUT 300)
add_smoke_target_test(workflow_smoke_accuracy_run accuracy_cost
  FIXTURES_REQUIRED workflow_smoke FIXTURES_SETUP workflow_accuracy)
add_test(NAME workflow_smoke_accuracy_outputs
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_accuracy.py outputs ${PROJECT_SOURCE_DIR} smoke)
set_tests_properties(workflow_smoke_accuracy_outputs PROPERTIES LABELS workflow_smoke TIMEOUT 300
  FIXTURES_REQUIRED workflow_accuracy)
# accuracy_knobs (the sweep without its reference run): its runs are the sweep's, so after it
# only its table runs; then its CSV and figure, with the same trend checks.
add_smoke_target_test(workflow_smoke_accuracy_knobs_run accuracy_knobs
  FIXTURES_REQUIRED workflow_accuracy FIXTURES_SETUP workflow_accuracy_knobs)
add_test(NAME workflow_smoke_accuracy_knobs_outputs
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_accuracy.py knobs ${PROJECT_SOURCE_DIR} smoke)
set_tests_properties(workflow_smoke_accuracy_knobs_outputs PROPERTIES LABELS workflow_smoke
  TIMEOUT 300 FIXTURES_REQUIRED workflow_accuracy_knobs)

# The SLURM profile (issue 8): a one-node cluster on localhost (scripts/slurm-local, started and
# stopped by fixtures, so it is stopped even when the run fails) builds `validation` again, each
# job through sbatch. Label workflow_smoke: it reuses the smoke profile's outputs.
set(slurm_dir ${CMAKE_BINARY_DIR}/slurm)
add_test(NAME workflow_slurm_start COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm-local start ${slurm_dir})
set_tests_properties(workflow_slurm_start PROPERTIES LABELS workflow_smoke TIMEOUT 120
  FIXTURES_SETUP slurm_cluster)
add_test(NAME workflow_slurm_validation
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_slurm.py ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${slurm_dir})
set_tests_properties(workflow_slurm_validation PROPERTIES LABELS workflow_smoke TIMEOUT 1500
  RUN_SERIAL TRUE FIXTURES_REQUIRED "slurm_cluster;workflow_smoke")
add_test(NAME workflow_slurm_stop COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm-local stop ${slurm_dir})
set_tests_properties(workflow_slurm_stop PROPERTIES LABELS workflow_smoke TIMEOUT 120
  FIXTURES_CLEANUP slurm_cluster)
