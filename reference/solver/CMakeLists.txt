# The step (solver.cpp) and what it shares with the passes; below it, engine/: the passes, their
# kernels and the threads (docs/architecture.md).
target_sources(demkit_reference PRIVATE solver.cpp checkpoint.cpp finite_check.cpp builder.cpp dt_rules.cpp
                                        engine/team.cpp engine/balance.cpp engine/body_pass.cpp
                                        engine/sphere_pass.cpp engine/rigid_pass.cpp engine/pair_pass.cpp
                                        engine/pair_kernel.cpp engine/pair_batch.cpp engine/wall_pass.cpp
                                        engine/wall_batch.cpp)
# The batched kernel must give the scalar kernel's bits at every vector width: no contracted
# multiply-add (its AVX-512 clone could otherwise use FMA) and sqrt without errno (so that it
# vectorises; the result is the same).
set_source_files_properties(engine/pair_batch.cpp engine/sphere_pass.cpp engine/rigid_pass.cpp engine/wall_batch.cpp TARGET_DIRECTORY demkit_reference PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno;-fno-trapping-math")

add_executable(test_solver tests/test_solver.cpp tests/test_bed_checksum.cpp tests/test_wall_rolling.cpp
                           tests/test_solver_faults.cpp tests/test_finite_check.cpp
                           tests/test_balance.cpp tests/test_polydisperse.cpp)
target_link_libraries(test_solver PRIVATE demkit_reference GTest::gtest_main)
# The shared bed of `demkit bench bed`: ../shared beside the checkout (or beside the worktree
# folder when the checkout is a git worktree one level down); the test skips when absent.
set(_bed "${PROJECT_SOURCE_DIR}/../shared/scenes/settled-bed-4407.csv")
if(NOT EXISTS "${_bed}" AND EXISTS "${PROJECT_SOURCE_DIR}/../../shared/scenes/settled-bed-4407.csv")
  set(_bed "${PROJECT_SOURCE_DIR}/../../shared/scenes/settled-bed-4407.csv")
endif()
# DEMKIT_NATIVE (-march=native) builds contract multiply-adds: the bed's bits differ and
# BedChecksum skips there (its value is defined on the portable build).
target_compile_definitions(test_solver PRIVATE DEMKIT_BED_CSV="${_bed}"
                                               DEMKIT_NATIVE_BUILD=$<BOOL:${DEMKIT_NATIVE}>)
gtest_discover_tests(test_solver PROPERTIES LABELS unit)
