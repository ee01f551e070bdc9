add_executable(demkit main.cpp cmd_contact.cpp cmd_oracle.cpp cmd_cases.cpp cmd_bench.cpp cmd_verify.cpp cmd_uniaxial.cpp)
target_include_directories(demkit PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(demkit PRIVATE demkit_cases demkit_verify CLI11::CLI11)
set_target_properties(demkit PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
