# demkit_cases: the data-driven case runner. The one library that uses both derivations
# (reference/ and oracles/), through cases/lib/adapters.
add_library(demkit_cases STATIC lib/adapters.cpp lib/case_file.cpp lib/runner.cpp lib/golden.cpp lib/scene_case.cpp
                               lib/uniaxial_case.cpp lib/uniaxial_tasks.cpp lib/uniaxial_jobs.cpp)
target_include_directories(demkit_cases PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(demkit_cases PUBLIC demkit_reference demkit_oracles demkit_input demkit_verify)
# Every case file is registered as a ctest test in tests/CMakeLists.txt.
