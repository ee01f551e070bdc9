target_sources(demkit_reference PRIVATE solver.cpp builder.cpp dt_rules.cpp)

add_executable(test_solver tests/test_solver.cpp)
target_link_libraries(test_solver PRIVATE demkit_reference GTest::gtest_main)
gtest_discover_tests(test_solver PROPERTIES LABELS unit)
