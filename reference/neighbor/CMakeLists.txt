# reference/neighbor: cell grid -> half Verlet list with skin; sorted-key history merge.
target_sources(demkit_reference PRIVATE neighbor_list.cpp)

add_executable(test_ref_neighbor tests/test_neighbor_list.cpp)
target_link_libraries(test_ref_neighbor PRIVATE demkit_reference GTest::gtest_main)
gtest_discover_tests(test_ref_neighbor PROPERTIES LABELS unit)

