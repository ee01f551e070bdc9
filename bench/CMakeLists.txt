# Google Benchmark suites and the peer throughput comparison (ctest label `bench`, not in the
# default tier). Speed is measured here, never in a timed test.
add_executable(bench_contact bench_contact.cpp)
target_link_libraries(bench_contact PRIVATE demkit_reference benchmark::benchmark)
add_test(NAME bench:contact COMMAND bench_contact --benchmark_min_time=0.2)

add_executable(bench_solver bench_solver.cpp)
target_link_libraries(bench_solver PRIVATE demkit_reference benchmark::benchmark)
target_compile_definitions(bench_solver PRIVATE DEMKIT_BED_CSV="${PROJECT_SOURCE_DIR}/../shared/scenes/settled-bed-4407.csv")
add_test(NAME bench:solver-specialisation COMMAND bench_solver --benchmark_min_time=0.5)

# The shared settled bed on demkit and LAMMPS in the same run (skipped rows when lmp is absent).
add_test(NAME bench:bed-vs-lammps
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bed_vs_lammps.py $<TARGET_FILE:demkit>
                 ${PROJECT_SOURCE_DIR}/../shared/scenes/settled-bed-4407.csv --steps 20000
                 --out ${PROJECT_BINARY_DIR}/bench-results)
set_tests_properties(bench:contact bench:solver-specialisation bench:bed-vs-lammps PROPERTIES LABELS "bench")

add_executable(bench_neighbor bench_neighbor.cpp)
target_link_libraries(bench_neighbor PRIVATE demkit_reference benchmark::benchmark)
