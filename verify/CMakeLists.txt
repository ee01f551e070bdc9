# demkit_verify: judging other EEPA implementations (issue 4) against the oracles. Links the
# oracles and the strict input layer, never the reference solver (checked below).
add_library(demkit_verify STATIC
  law_input.cpp
  faults.cpp
  model.cpp
  tolerance.cpp
  trace.cpp
  cause.cpp
  judge.cpp
  format.cpp
  report_trace.cpp
  precision.cpp
  plain_dem.cpp
  collision_check.cpp
  dt_study.cpp
  report_collision.cpp
  plugin.cpp
  drive_path.cpp
  plugin_check.cpp
  shrink.cpp
  fuzz.cpp
  report_plugin.cpp
  coverage.cpp
  report_coverage.cpp
)
target_include_directories(demkit_verify PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(demkit_verify PUBLIC demkit_oracles demkit_input demkit_input_oracles PRIVATE ${CMAKE_DL_LIBS})

add_executable(demkit_verify_dt_study tools/dt_study.cpp)
target_link_libraries(demkit_verify_dt_study PRIVATE demkit_verify)

# ---- tests (ctest label `unit`; every name starts with "verify": ctest -R '^verify') ----------
add_executable(demkit_verify_tests
  tests/test_model.cpp
  tests/test_trace_judge.cpp
  tests/test_collision.cpp
  tests/test_paths.cpp
  tests/test_mutants.cpp
  tests/test_variants.cpp
  tests/test_plugin_check.cpp
  tests/test_coverage.cpp
  tests/test_trace_precision.cpp
)
target_link_libraries(demkit_verify_tests PRIVATE demkit_verify GTest::gtest GTest::gtest_main)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/test_tmp)
target_compile_definitions(demkit_verify_tests PRIVATE
  DEMKIT_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/test_tmp"
  DEMKIT_PLUGIN_DIR="${PROJECT_BINARY_DIR}/plugins")
add_dependencies(demkit_verify_tests ${DEMKIT_MUTANT_TARGETS} ${DEMKIT_VARIANT_TARGETS}
                 demkit_plugin_eepa_correct)
gtest_discover_tests(demkit_verify_tests
  TEST_PREFIX "verify."
  PROPERTIES LABELS unit
  DISCOVERY_TIMEOUT 60)

# The command forms, exit codes and bad input of `demkit verify` (tests/verify_cli.cmake).
add_test(NAME verify:cli
  COMMAND ${CMAKE_COMMAND} -DDEMKIT=$<TARGET_FILE:demkit> -DPLUGINS=${PROJECT_BINARY_DIR}/plugins
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli -P ${PROJECT_SOURCE_DIR}/tests/verify_cli.cmake)
set_tests_properties(verify:cli PROPERTIES LABELS unit)

# verify judges with the oracles alone: it never includes or links the reference solver.
add_test(NAME verify:does-not-use-reference
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
          "-DLINKS=$<JOIN:$<TARGET_PROPERTY:demkit_verify,LINK_LIBRARIES>,|>"
          -P ${PROJECT_SOURCE_DIR}/tests/verify_isolation.cmake)
set_tests_properties(verify:does-not-use-reference PROPERTIES LABELS unit)

# The LIGGGHTS peer (cases/peers/liggghts/): runs LIGGGHTS 3.8 on the standard paths and
# collisions, judges every trace with `demkit verify trace`, asserts the expected verdicts
# (expected_verdicts.csv) and writes build/peers/liggghts/report.md. Skipped (77) without LIGGGHTS.
add_test(NAME peers:liggghts
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/cases/peers/liggghts/judge.py
          --demkit $<TARGET_FILE:demkit> --out ${PROJECT_BINARY_DIR}/peers/liggghts)
set_tests_properties(peers:liggghts PROPERTIES LABELS "peers" SKIP_RETURN_CODE 77 TIMEOUT 600)

# Real LIGGGHTS traces reprinted with %.6g and %.4g (verify/tests/liggghts_precision.py): the
# verdicts that must survive how other codes print numbers (issue 10 item 10).
add_test(NAME peers:liggghts-precision
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/liggghts_precision.py
          --demkit $<TARGET_FILE:demkit> --out ${PROJECT_BINARY_DIR}/peers/liggghts-precision)
set_tests_properties(peers:liggghts-precision PROPERTIES LABELS "peers" SKIP_RETURN_CODE 77 TIMEOUT 300)
# LIGGGHTS 3.8 runs SPEC §6's uniaxial test (cases/peers/liggghts-uniaxial/): the reduced check
# (one seed, one level of the reduced case) in the default tier; the full comparison (both flow
# functions, the verdict, the race) under peers-full. Both skipped (77) without LIGGGHTS.
add_test(NAME peers:liggghts-uniaxial
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/cases/peers/liggghts-uniaxial/test_reduced.py
          --out ${PROJECT_BINARY_DIR}/peers/liggghts-uniaxial --demkit $<TARGET_FILE:demkit>)
set_tests_properties(peers:liggghts-uniaxial PROPERTIES LABELS "peers" SKIP_RETURN_CODE 77 TIMEOUT 2400)
add_test(NAME peers-full:liggghts-uniaxial
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/cases/peers/liggghts-uniaxial/run_all.py
          --case ${PROJECT_SOURCE_DIR}/cases/uniaxial/reduced.json --demkit $<TARGET_FILE:demkit>
          --out ${PROJECT_BINARY_DIR}/peers/liggghts-uniaxial-full)
set_tests_properties(peers-full:liggghts-uniaxial PROPERTIES LABELS "peers-full" SKIP_RETURN_CODE 77 TIMEOUT 21600)
# LIGGGHTS runs as an Open MPI singleton; two of them starting at once under `ctest -j` have
# failed with a session-directory error on this machine, so the LIGGGHTS tests never overlap.
set_tests_properties(peers:liggghts peers:liggghts-precision peers:liggghts-uniaxial peers-full:liggghts-uniaxial
                     PROPERTIES RESOURCE_LOCK liggghts)

# The self-test of `demkit verify uniaxial` (issue 24 item 5) on the kit's own curves
# (verify/tests/bulk/README.md): agree, the friction-limit variant deviates, a doubled platen
# speed is a protocol deviation, one seed is undecided, an early eta_c is refused.
add_test(NAME verify:bulk-self-test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/bulk/self_test.py
          $<TARGET_FILE:demkit> ${CMAKE_CURRENT_BINARY_DIR}/bulk_self_test)
set_tests_properties(verify:bulk-self-test PROPERTIES LABELS unit)

# --diagnose (issue 24 item 3): the self-test's total-normal curves against the SPEC-default
# golden source; a kit run of the reduced case (friction_limit=total-normal, seeds 13-15,
# 16 kPa: about 16 CPU-s) must remove the deviation; a run declaring no difference gets "no
# declared variant"; a contact-level verdict as the source (2 seeds) and a case file as the
# reference (1 seed): 46 CPU-s in all, measured (verify/tests/bulk/diagnose_test.py).
add_test(NAME verify:bulk-diagnose
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/bulk/diagnose_test.py
          $<TARGET_FILE:demkit> ${CMAKE_CURRENT_BINARY_DIR}/bulk_diagnose)
set_tests_properties(verify:bulk-diagnose PROPERTIES LABELS "unit;uniaxial" TIMEOUT 900)
