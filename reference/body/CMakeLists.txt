# reference/body: spheres, clumps, exact mass properties of unions of spheres.
target_sources(demkit_reference PRIVATE clump.cpp mass_properties.cpp mass_pairwise.cpp
                                         mass_quadrature.cpp)

add_executable(test_ref_body tests/test_clump.cpp)
target_link_libraries(test_ref_body PRIVATE demkit_reference GTest::gtest_main)
gtest_discover_tests(test_ref_body PROPERTIES LABELS unit)
target_link_libraries(test_ref_body PRIVATE GSL::gsl)
