# Every C/C++ source the project owns follows .clang-format (Debian's clang-format 14):
#   cmake -DROOT=<source dir> -DCLANG_FORMAT=<clang-format> -P format_check.cmake
# Fails listing the files clang-format would change (fix: clang-format -i FILE).
# NOT YET REGISTERED: 196 of 206 files need the one-time reformat first (issue 7 item 5). Then add
# to tests/CMakeLists.txt:
#   # Formatting: every C/C++ file the project owns follows .clang-format (Debian's clang-format 14).
#   find_program(DEMKIT_CLANG_FORMAT NAMES clang-format-14 clang-format)
#   if(DEMKIT_CLANG_FORMAT)
#     add_test(NAME unit:format
#              COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DCLANG_FORMAT=${DEMKIT_CLANG_FORMAT}
#                      -P ${CMAKE_CURRENT_SOURCE_DIR}/format_check.cmake)
#   else()
#     add_test(NAME unit:format COMMAND ${CMAKE_COMMAND} -E echo "clang-format not found: apt-get install clang-format")
#     set_tests_properties(unit:format PROPERTIES WILL_FAIL TRUE)
#   endif()
#   set_tests_properties(unit:format PROPERTIES LABELS "unit")
set(dirs reference oracles cases/lib verify input cli bench include plugins examples fuzz)
set(files "")
foreach(d IN LISTS dirs)
  if(EXISTS ${ROOT}/${d})
    file(GLOB_RECURSE f ${ROOT}/${d}/*.c ${ROOT}/${d}/*.h ${ROOT}/${d}/*.cpp ${ROOT}/${d}/*.hpp)
    list(APPEND files ${f})
  endif()
endforeach()
list(LENGTH files n)
if(n LESS 150)
  message(FATAL_ERROR "only ${n} files found below ${ROOT}: the glob is wrong")
endif()
set(bad "")
foreach(f IN LISTS files)
  execute_process(COMMAND ${CLANG_FORMAT} --style=file --dry-run --Werror ${f}
                  WORKING_DIRECTORY ${ROOT} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    file(RELATIVE_PATH rel ${ROOT} ${f})
    list(APPEND bad ${rel})
  endif()
endforeach()
if(bad)
  list(LENGTH bad nb)
  list(JOIN bad "\n  " text)
  message(FATAL_ERROR "${nb} of ${n} files are not formatted (clang-format -i FILE):\n  ${text}")
endif()
message(STATUS "format: ${n} files follow .clang-format")
