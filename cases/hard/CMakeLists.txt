# Hard numerical cases (label `hard`, in the default tier): the scene cases *.json here are
# registered with every other case (tests/CMakeLists.txt); test_hard.cpp holds the ones that need
# their own checks (long runs at rest, the dt sweep across the stability limit, refusals).
add_executable(test_hard test_hard.cpp test_hard_long.cpp test_hard_checkpoint.cpp
                         test_hard_nan.cpp)
target_link_libraries(test_hard PRIVATE demkit_scene demkit_oracles GTest::gtest_main)
target_include_directories(test_hard PRIVATE ${PROJECT_SOURCE_DIR})
gtest_discover_tests(test_hard TEST_PREFIX "hard." PROPERTIES LABELS hard DISCOVERY_TIMEOUT 60)

# A demkit run killed at six moments leaves its outputs complete (identical to the uninterrupted
# run's) or absent.
add_test(NAME hard:killed-run-outputs
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/kill_run.py --demkit $<TARGET_FILE:demkit>
                 --work ${CMAKE_CURRENT_BINARY_DIR}/kill_run)
set_tests_properties(hard:killed-run-outputs PROPERTIES LABELS hard TIMEOUT 300)

# A uniaxial run killed at any moment (at its checkpoints, or at fractions of its wall time) and
# resumed with `demkit run --resume` gives the uninterrupted run's result and curves bitwise;
# other parameters, a truncated and a foreign checkpoint are refused (exit 2).
add_test(NAME hard:resumed-uniaxial-run
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/resume_uniaxial.py $<TARGET_FILE:demkit>
                 ${CMAKE_CURRENT_BINARY_DIR}/resume_uniaxial)
set_tests_properties(hard:resumed-uniaxial-run PROPERTIES LABELS hard TIMEOUT 300 PROCESSORS 2)
