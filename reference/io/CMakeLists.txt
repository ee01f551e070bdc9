# reference/io: outputs of scene runs (CSV time series, VTK legacy snapshots), written to a
# temporary file and renamed, so a reader never sees a half-written file.
target_sources(demkit_reference PRIVATE atomic_file.cpp csv_series.cpp vtk.cpp)

add_executable(test_ref_io tests/test_io.cpp)
target_link_libraries(test_ref_io PRIVATE demkit_reference GTest::gtest_main)
target_compile_definitions(test_ref_io PRIVATE DEMKIT_TMP="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(test_ref_io PROPERTIES LABELS unit)
