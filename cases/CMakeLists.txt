# demkit_cases: the data-driven case runner (probes, truths, goldens, the report). It runs the
# reference solver and compares with the oracles; with cli/ the only code that sees both.
add_library(demkit_cases STATIC
  lib/case_file.cpp lib/runner.cpp lib/golden.cpp lib/report.cpp
  lib/scene_case.cpp lib/scene_view.cpp lib/probes.cpp lib/truths.cpp lib/truth_collision.cpp
  lib/oblique_truth.cpp lib/scene_golden.cpp
  lib/uniaxial_spec.cpp lib/uniaxial_run.cpp lib/uniaxial_golden.cpp lib/uniaxial_tasks.cpp lib/uniaxial_jobs.cpp
  bulk/bulk_run.cpp bulk/bulk_measure.cpp bulk/welch.cpp bulk/bulk_judge.cpp
  bulk/bulk_variants.cpp bulk/bulk_diagnose.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/build_id.cpp)
# build_id.cpp: the commit of the build (cases/lib/build_id.hpp), rewritten at every build only
# when it changes.
add_custom_target(demkit_build_id
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/build_id.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/build_id.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/build_id.cpp
  COMMENT "demkit build id (git describe)")
add_dependencies(demkit_cases demkit_build_id)
target_include_directories(demkit_cases PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(demkit_cases PUBLIC demkit_scene demkit_reference demkit_oracles demkit_input
                                           demkit_input_oracles)
# Every case file is registered as a ctest test in tests/CMakeLists.txt.
add_subdirectory(hard)

# cases/bulk (demkit verify uniaxial): Welch's test against GSL, the measurement of interchange
# curves against closed forms and against the kit's own values (verify/tests/bulk/).
add_executable(demkit_bulk_tests bulk/tests/test_bulk.cpp bulk/tests/test_bulk_diagnose.cpp)
target_link_libraries(demkit_bulk_tests PRIVATE demkit_cases GSL::gsl GTest::gtest_main)
target_compile_definitions(demkit_bulk_tests PRIVATE
  DEMKIT_BULK_DIR="${PROJECT_SOURCE_DIR}/verify/tests/bulk")
gtest_discover_tests(demkit_bulk_tests PROPERTIES LABELS unit)
