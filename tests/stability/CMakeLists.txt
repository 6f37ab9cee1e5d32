# Stability, robustness and determinism tests (issue 10), label `stability`. Each drives the built
# mhdem through /usr/bin/python3 scripts; docs/robustness.md lists the cases and measured margins.
set(stab ${CMAKE_CURRENT_SOURCE_DIR})
set(work ${CMAKE_CURRENT_BINARY_DIR})

# Bad input never crashes or hangs: >= 1000 seeded mutations of the scenes, a particle CSV and a
# snapshot result (run_sanitized_fuzz.sh runs the same driver against an ASan+UBSan build).
add_test(NAME stability_fuzz_inputs
  COMMAND /usr/bin/python3 ${stab}/fuzz_inputs.py $<TARGET_FILE:mhdem> ${PROJECT_SOURCE_DIR}/configs/scenes
          ${work}/fuzz --seed 20240610 --cases 1500 --jobs 2)
set_tests_properties(stability_fuzz_inputs PROPERTIES LABELS stability TIMEOUT 600)

# The shared 400-disk specimen (UCM, 0.2 MPa drained under p0 = 10 MPa) the hard cases start from.
set(hard ${stab}/hard_cases.py)
add_test(NAME stability_specimen COMMAND /usr/bin/python3 ${hard} run $<TARGET_FILE:mhdem> ${work}/hard specimen)
set_tests_properties(stability_specimen PROPERTIES LABELS stability TIMEOUT 300
  FIXTURES_SETUP stability_specimen)

# Same scene and seed, 1 and 2 threads: bitwise-identical datasets (lumped and gridded fluid).
add_test(NAME stability_determinism
  COMMAND /usr/bin/python3 ${stab}/determinism.py $<TARGET_FILE:mhdem> ${work}/determinism
          ${work}/hard/specimen.h5)
set_tests_properties(stability_determinism PROPERTIES LABELS stability TIMEOUT 600
  FIXTURES_REQUIRED stability_specimen)

# Conflicting scene values are config errors at load time for `run` too (exit 2, not 3 from the
# stage): bonding.max_gap >= half the neighbour skin (`check` is covered by cli_bad_scene_*).
add_test(NAME stability_run_max_gap_above_half_skin
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/unit/io/expect_exit2.sh stages.1.bonding.max_gap
          $<TARGET_FILE:mhdem> run
          ${PROJECT_SOURCE_DIR}/tests/unit/io/bad_scenes/bonding_max_gap_above_half_skin.yaml
          -o ${work}/max_gap.h5 --quiet)
set_tests_properties(stability_run_max_gap_above_half_skin PROPERTIES LABELS stability TIMEOUT 60)

# Hard cases: finite, calm, inside the walls, every disk kept; then the energy balance of each
# (which needs the energy recorder, outputs.record: [energy], and fails until it exists).
foreach(case stiff_bonds stiff_fluid liquefaction monotonic_breakage low_confinement size_ratio
             large_20000 undamped_elastic)
  add_test(NAME stability_${case} COMMAND /usr/bin/python3 ${hard} run $<TARGET_FILE:mhdem> ${work}/hard ${case})
  set_tests_properties(stability_${case} PROPERTIES LABELS stability TIMEOUT 900
    FIXTURES_REQUIRED stability_specimen FIXTURES_SETUP stability_result_${case})
  add_test(NAME stability_energy_${case} COMMAND /usr/bin/python3 ${hard} energy ${work}/hard ${case})
  set_tests_properties(stability_energy_${case} PROPERTIES LABELS stability TIMEOUT 60
    FIXTURES_REQUIRED stability_result_${case})
endforeach()

# ---- issue 10 item 4, checkpoints and --resume (kill -9, resume, bitwise compare) ----------
add_test(NAME stability_resume_after_kill
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/resume_after_kill.py $<TARGET_FILE:mhdem>
          ${CMAKE_CURRENT_BINARY_DIR}/resume_after_kill ${PROJECT_SOURCE_DIR}/configs/scenes/demo_compress.yaml
          --set particles.count=300)
set_tests_properties(stability_resume_after_kill PROPERTIES LABELS stability TIMEOUT 300)
# ---- end issue 10 item 4 ----------------------------------------------------------------------
