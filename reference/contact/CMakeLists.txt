target_sources(demkit_reference PRIVATE params.cpp law.cpp)

add_executable(test_contact tests/test_eepa.cpp tests/test_tangential.cpp tests/test_rolling.cpp tests/test_hertz_mindlin.cpp)
target_link_libraries(test_contact PRIVATE demkit_reference GTest::gtest_main)
gtest_discover_tests(test_contact PROPERTIES LABELS unit)
