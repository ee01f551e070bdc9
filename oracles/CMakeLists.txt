# demkit oracles — the independent truth (see ../../shared/DESIGN.md).
# Never include or link reference/: enforced by the tests `oracles.isolation.*` below.
include(GNUInstallDirs)

add_library(demkit_oracles
  src/law.cpp
  src/path.cpp
  src/roots.cpp
  src/event_ode.cpp
  src/collision.cpp
  src/collision_analytic.cpp
  src/collision_odeint.cpp
  src/capture.cpp
  src/closed_forms.cpp
  src/hertz.cpp
  src/friction.cpp
  src/oblique.cpp
)
add_library(demkit::oracles ALIAS demkit_oracles)
target_compile_features(demkit_oracles PUBLIC cxx_std_20)
target_include_directories(demkit_oracles
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Public headers need nothing but the standard library; GSL and Boost.Odeint are private.
target_link_libraries(demkit_oracles PRIVATE GSL::gsl Boost::headers)
set_target_properties(demkit_oracles PROPERTIES EXPORT_NAME oracles)

install(TARGETS demkit_oracles EXPORT demkitTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/demkit/oracles
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/demkit
  FILES_MATCHING PATTERN "*.hpp")

# ---- tests (ctest label `oracle`) -------------------------------------------------------------
if(BUILD_TESTING OR NOT DEFINED BUILD_TESTING)
  add_executable(demkit_oracles_tests
    tests/test_law_path.cpp
    tests/test_closed_forms.cpp
    tests/test_collision_analytic.cpp
    tests/test_collision_sweep.cpp
    tests/test_collision_general.cpp
    tests/test_capture.cpp
    tests/test_hertz.cpp
    tests/test_friction.cpp
    tests/test_oblique.cpp
  )
  target_link_libraries(demkit_oracles_tests PRIVATE demkit::oracles GTest::gtest GTest::gtest_main)
  gtest_discover_tests(demkit_oracles_tests
    TEST_PREFIX "oracles."
    PROPERTIES LABELS oracle
    DISCOVERY_TIMEOUT 60)

  # Isolation: no file under oracles/ includes a reference/ header ...
  add_test(NAME oracles.isolation.no_reference_includes
    COMMAND ${CMAKE_COMMAND} -DMODE=includes -DSCAN_DIR=${CMAKE_CURRENT_SOURCE_DIR}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_isolation.cmake)
  # ... the scanner does catch one (a planted file in the build tree must make it fail) ...
  set(_plant_dir ${CMAKE_CURRENT_BINARY_DIR}/isolation_selftest)
  file(MAKE_DIRECTORY ${_plant_dir})
  file(WRITE ${_plant_dir}/planted.cpp "#  include <demkit/reference/contact/eepa.hpp>\n")
  add_test(NAME oracles.isolation.scanner_selftest
    COMMAND ${CMAKE_COMMAND} -DMODE=includes -DSCAN_DIR=${_plant_dir}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_isolation.cmake)
  set_tests_properties(oracles.isolation.scanner_selftest PROPERTIES WILL_FAIL TRUE)
  # ... and neither the library nor its tests link (or see the include directory of) reference/.
  add_test(NAME oracles.isolation.no_reference_link
    COMMAND ${CMAKE_COMMAND} -DMODE=links
            "-DLINKS=$<JOIN:$<TARGET_PROPERTY:demkit_oracles,LINK_LIBRARIES>,|>|$<JOIN:$<TARGET_PROPERTY:demkit_oracles,INTERFACE_LINK_LIBRARIES>,|>|$<JOIN:$<TARGET_PROPERTY:demkit_oracles_tests,LINK_LIBRARIES>,|>"
            "-DINCS=$<JOIN:$<TARGET_PROPERTY:demkit_oracles,INCLUDE_DIRECTORIES>,|>|$<JOIN:$<TARGET_PROPERTY:demkit_oracles_tests,INCLUDE_DIRECTORIES>,|>"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_isolation.cmake)
  set_tests_properties(oracles.isolation.no_reference_includes oracles.isolation.scanner_selftest
                       oracles.isolation.no_reference_link PROPERTIES LABELS oracle)
endif()
