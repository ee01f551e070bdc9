# verify:package-consumer: install demkit into a temporary prefix, configure and build
# examples/consumer against it, run it and check its numbers (README: 0.4, 1.6744e-4 s,
# 3.5153e-6 m). Run as: cmake -DBUILD=<demkit build> -DSRC=<examples/consumer> -DWORK=<tmp>
#                             -DGENERATOR=<generator> -P consumer_test.cmake
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK})
function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (exit ${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "ok  ${what}")
  set(OUT "${out}" PARENT_SCOPE)
endfunction()
step("install into ${WORK}/prefix" ${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix)
foreach(f lib/cmake/demkit/demkitConfig.cmake lib/cmake/demkit/demkitConfigVersion.cmake
          lib/cmake/demkit/demkitTargets.cmake include/demkit/contact_plugin.h
          include/demkit/oracles/oracles.hpp)
  if(NOT EXISTS ${WORK}/prefix/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
step("configure the consumer" ${CMAKE_COMMAND} -S ${SRC} -B ${WORK}/build -G ${GENERATOR}
     -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${WORK}/prefix
     "-DCMAKE_EXE_LINKER_FLAGS=${LINK_FLAGS}")
step("build the consumer" ${CMAKE_COMMAND} --build ${WORK}/build)
step("run the consumer" ${WORK}/build/consumer)
if(NOT OUT MATCHES "restitution 0\\.4(0000000|\n| )" OR NOT OUT MATCHES "contact_time 0\\.0001674(3[5-9]|4[0-4])"
   OR NOT OUT MATCHES "max_overlap 3\\.515(2[5-9]|3[0-4])" OR NOT OUT MATCHES "plugin_abi 1\n" OR NOT OUT MATCHES "consumer: ok")
  message(FATAL_ERROR "unexpected consumer output:\n${OUT}")
endif()
# the package must not point back into the build or source tree
file(READ ${WORK}/prefix/lib/cmake/demkit/demkitTargets.cmake targets)
if(targets MATCHES "${BUILD}")
  message(FATAL_ERROR "demkitTargets.cmake refers to the build tree ${BUILD}")
endif()
message(STATUS "consumer output: ${OUT}")
