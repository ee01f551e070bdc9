# demkit_input: strict user input (JSON blocks of SPEC §9, numeric CSV). Neutral: used by the
# scene layer (reference/scene), cases/, verify/ and cli/; never by the solver core or oracles/.
add_library(demkit_input STATIC json_reader.cpp law_block.cpp csv.cpp near_name.cpp text_encoding.cpp)
target_include_directories(demkit_input PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(demkit_input PUBLIC nlohmann_json::nlohmann_json)

# demkit_input_oracles: the one LawBlock -> oracles::Law conversion, for verify/ and cases/lib.
add_library(demkit_input_oracles STATIC oracle_law.cpp)
target_link_libraries(demkit_input_oracles PUBLIC demkit_input demkit_oracles)

add_executable(test_input tests/test_input.cpp tests/test_input_hints.cpp)
target_link_libraries(test_input PRIVATE demkit_input GTest::gtest_main)
target_compile_definitions(test_input PRIVATE DEMKIT_TMP="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(test_input PROPERTIES LABELS unit)
