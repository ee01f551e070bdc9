# Google Benchmark suites and the peer throughput comparison (ctest label `bench`, not in the
# default tier). Speed is measured here, never in a timed test.
# The shared bed: ../shared next to the checkout (or two levels up, for a git worktree in wt/NAME).
find_file(DEMKIT_BED_CSV_PATH settled-bed-4407.csv
          PATHS ${PROJECT_SOURCE_DIR}/../shared/scenes ${PROJECT_SOURCE_DIR}/../../shared/scenes NO_DEFAULT_PATH)
add_executable(bench_contact bench_contact.cpp)
target_link_libraries(bench_contact PRIVATE demkit_reference benchmark::benchmark)
add_test(NAME bench:contact COMMAND bench_contact --benchmark_min_time=0.2)

add_executable(bench_solver bench_solver.cpp)
target_link_libraries(bench_solver PRIVATE demkit_reference benchmark::benchmark)
target_compile_definitions(bench_solver PRIVATE DEMKIT_BED_CSV="${DEMKIT_BED_CSV_PATH}")
add_test(NAME bench:solver-specialisation COMMAND bench_solver --benchmark_min_time=0.5)

# The shared settled bed on demkit, LAMMPS and LIGGGHTS in the same run (bench/peers.py; a missing
# peer is reported as missing).
add_test(NAME bench:peers
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/peers.py $<TARGET_FILE:demkit>
                 ${DEMKIT_BED_CSV_PATH} --steps 20000 --repeat 1 --out ${PROJECT_BINARY_DIR}/bench-results)
set_tests_properties(bench:contact bench:solver-specialisation bench:peers PROPERTIES LABELS "bench")

add_executable(bench_neighbor bench_neighbor.cpp)
target_link_libraries(bench_neighbor PRIVATE demkit_reference benchmark::benchmark)

# Instruction-count regression tracking (ctest label `perf`, not in the default tier):
# bench/perf_check.py runs perf_counts' workloads under callgrind against the committed baseline
# bench/baselines/callgrind.json (fails on > 3 % growth). Accept a new baseline and print the diff:
# ./kit bench --accept-baseline.
add_executable(perf_counts perf_counts.cpp)
target_link_libraries(perf_counts PRIVATE demkit_reference)
target_compile_definitions(perf_counts PRIVATE DEMKIT_BED_CSV="${DEMKIT_BED_CSV_PATH}")
set(DEMKIT_PERF_CHECK /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/perf_check.py
    --binary $<TARGET_FILE:perf_counts> --baseline ${CMAKE_CURRENT_SOURCE_DIR}/baselines/callgrind.json)
add_test(NAME perf:callgrind-counts COMMAND ${DEMKIT_PERF_CHECK}
         --json ${PROJECT_BINARY_DIR}/bench-results/callgrind_counts.json)
# The same check on a deliberately slowed build of the workloads (DEMKIT_PERF_SLOWDOWN=1 pads the
# kernel loops and every bed step inside the measured region): must report the regression.
add_test(NAME perf:slowed-kernel-caught COMMAND ${DEMKIT_PERF_CHECK} --only kernel-eepa-n1 --only kernel-tangential
         --only bed-hooke --expect-regression)
set_tests_properties(perf:slowed-kernel-caught PROPERTIES ENVIRONMENT "DEMKIT_PERF_SLOWDOWN=1")
# Labels perf and bench: any `-LE 'full|bench'` (the default tier, .ci) leaves them out.
set_tests_properties(perf:callgrind-counts perf:slowed-kernel-caught PROPERTIES LABELS "perf;bench"
                     SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# Rainfall fill of the scaling beds (bench/scaling.py, scenes in bench/scenes/).
add_executable(bench_fill bench_fill.cpp)
target_link_libraries(bench_fill PRIVATE demkit_scene nlohmann_json::nlohmann_json)

# Speed against error of the two-body driver (bench/fronts.py) and the machine's limits
# (bench/limit.py).
add_executable(bench_collision bench_collision.cpp)
target_link_libraries(bench_collision PRIVATE demkit_reference nlohmann_json::nlohmann_json)
add_executable(bench_stream bench_stream.cpp)
target_link_libraries(bench_stream PRIVATE OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
