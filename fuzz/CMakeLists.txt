# libFuzzer targets (./kit fuzz; built only with -DDEMKIT_FUZZ=ON, clang, in build-fuzz/).
# One per parser of user input; see fuzz/README.md.
set(DEMKIT_FUZZ_TARGETS fuzz_law fuzz_case fuzz_scene fuzz_path_csv fuzz_trace)
foreach(t ${DEMKIT_FUZZ_TARGETS})
  add_executable(${t} ${t}.cpp)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_law PRIVATE demkit_verify demkit_input)
target_link_libraries(fuzz_case PRIVATE demkit_cases)
target_link_libraries(fuzz_scene PRIVATE demkit_reference demkit_input)
target_link_libraries(fuzz_path_csv PRIVATE demkit_verify demkit_input)
target_link_libraries(fuzz_trace PRIVATE demkit_verify demkit_input)
add_custom_target(fuzz_all DEPENDS ${DEMKIT_FUZZ_TARGETS})
