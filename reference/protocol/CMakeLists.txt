# reference/protocol: stage programs that drive a Solver (JSON-free). The uniaxial flow-function
# test of SPEC §6: rain fill, confined consolidation, unloading, unconfined compression.
target_sources(demkit_reference PRIVATE uniaxial_setup.cpp uniaxial_measure.cpp uniaxial.cpp uniaxial_stop.cpp)

add_executable(test_protocol tests/test_uniaxial.cpp tests/test_uniaxial_stop.cpp)
target_link_libraries(test_protocol PRIVATE demkit_reference GTest::gtest_main)
gtest_discover_tests(test_protocol PROPERTIES LABELS unit)
