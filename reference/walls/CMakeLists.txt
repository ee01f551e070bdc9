# reference/walls: plane / disk / cylinder-inside walls, Hertz–Mindlin wall force, motion programs.
target_sources(demkit_reference PRIVATE wall_set.cpp)

add_executable(test_ref_walls tests/test_wall_geometry.cpp tests/test_wall_motion.cpp tests/test_wall_force.cpp)
target_link_libraries(test_ref_walls PRIVATE demkit_reference GTest::gtest_main)
gtest_discover_tests(test_ref_walls PROPERTIES LABELS unit)
