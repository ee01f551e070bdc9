# examples/consumer is a separate project (find_package(demkit)); it is not part of this build.
# The test builds it against an install of this build into a temporary prefix.
# An instrumented build (cmake/sanitize.cmake) installs instrumented libraries: the consumer must
# link the sanitizer runtimes too (else: undefined reference to __asan_*).
set(_demkit_consumer_link "")
if(DEMKIT_SANITIZE OR DEMKIT_FUZZ)
  set(_demkit_consumer_link "-fsanitize=address,undefined")
endif()
add_test(NAME verify:package-consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer-test "-DGENERATOR=${CMAKE_GENERATOR}"
          "-DLINK_FLAGS=${_demkit_consumer_link}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(verify:package-consumer PROPERTIES LABELS unit TIMEOUT 300)
