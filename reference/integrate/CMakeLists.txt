# reference/integrate: velocity Verlet + NO_SQUISH rigid-body rotation (structure of arrays).
target_sources(demkit_reference PRIVATE rigid_body.cpp)

add_executable(test_ref_integrate tests/test_rigid_body.cpp)
# GSL: Jacobi elliptic functions for the exact torque-free asymmetric top.
target_link_libraries(test_ref_integrate PRIVATE demkit_reference GTest::gtest_main GSL::gsl)
gtest_discover_tests(test_ref_integrate PROPERTIES LABELS unit)
