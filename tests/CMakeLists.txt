# Case registration and whole-program tests.
#
# Every cases/<group>/<name>.json (not *.golden.json) becomes the ctest test `case:<group>/<name>`
# running `demkit check`, with the labels listed in the case file. Adding a case is adding two
# files (the case and its golden). The rule is cases::is_case_file's (cases/lib/report.hpp), which
# `demkit report` and `goldens --all` use: exactly one folder below cases/; JSON deeper below
# (a peer code's report/ with its verdicts and timings) is data, never a case.
file(GLOB demkit_case_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/*/*.json)
foreach(f IN LISTS demkit_case_files)
  if(f MATCHES "\\.golden\\.json$")
    continue()
  endif()
  file(READ ${f} doc)
  string(JSON id ERROR_VARIABLE err GET "${doc}" case)
  if(err)
    message(FATAL_ERROR "${f}: no \"case\" key (${err})")
  endif()
  set(labels "")
  string(JSON nlabels ERROR_VARIABLE err LENGTH "${doc}" labels)
  if(NOT err AND nlabels GREATER 0)
    math(EXPR last "${nlabels} - 1")
    foreach(i RANGE ${last})
      string(JSON l GET "${doc}" labels ${i})
      list(APPEND labels ${l})
    endforeach()
  endif()
  add_test(NAME case:${id} COMMAND demkit check ${f})
  set_tests_properties(case:${id} PROPERTIES LABELS "${labels}")
  if(id MATCHES "^uniaxial/")  # uniaxial cases run their seeds and levels as 2 processes
    set_tests_properties(case:${id} PROPERTIES PROCESSORS 2)
  endif()
endforeach()

# CLI contract tests: stable output forms and bad-input handling (exit 2, nothing on stdout).
add_test(NAME cli:contract
         COMMAND ${CMAKE_COMMAND} -DDEMKIT=$<TARGET_FILE:demkit> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_contract.cmake)
set_tests_properties(cli:contract PROPERTIES LABELS "unit")

# Uniaxial cases through the CLI: branched (child processes) == plain (one process) bitwise.
add_test(NAME cli:uniaxial-contract
         COMMAND ${CMAKE_COMMAND} -DDEMKIT=$<TARGET_FILE:demkit> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/uniaxial_cli
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/uniaxial_contract.cmake)
set_tests_properties(cli:uniaxial-contract PROPERTIES LABELS "unit" PROCESSORS 2)

# Scene cases through the CLI: run / check / goldens exit codes, --out files, bad input.
add_test(NAME cli:scene-contract
         COMMAND ${CMAKE_COMMAND} -DDEMKIT=$<TARGET_FILE:demkit> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/scene_cli
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/scene_contract.cmake)
set_tests_properties(cli:scene-contract PROPERTIES LABELS "unit")

# The whole dependency graph (docs/architecture.md): includes by directory, links by target.
set(demkit_graph_links "")
foreach(t demkit_input demkit_input_oracles demkit_oracles demkit_reference demkit_scene demkit_verify demkit_cases demkit)
  string(APPEND demkit_graph_links "|${t}=$<JOIN:$<TARGET_PROPERTY:${t},LINK_LIBRARIES>,,>")
endforeach()
set(demkit_graph_args -DROOT=${PROJECT_SOURCE_DIR} "-DLINKS=${demkit_graph_links}")
add_test(NAME unit:dependency-direction
         COMMAND ${CMAKE_COMMAND} ${demkit_graph_args} -P ${CMAKE_CURRENT_SOURCE_DIR}/dependency_direction.cmake)
# Self-tests: one planted violation each must make the check fail.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/planted_include.cpp "#include \"reference/scene/scene.hpp\"\n")
add_test(NAME unit:dependency-direction-catches-an-include
         COMMAND ${CMAKE_COMMAND} ${demkit_graph_args} -DPLANT_FILE=${CMAKE_CURRENT_BINARY_DIR}/planted_include.cpp
                 -DPLANT_AS=reference/solver/planted.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/dependency_direction.cmake)
add_test(NAME unit:dependency-direction-catches-a-link
         COMMAND ${CMAKE_COMMAND} ${demkit_graph_args} -DPLANT_LINK=demkit_reference=nlohmann_json::nlohmann_json
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/dependency_direction.cmake)
# Every include form resolves to the file it names: from the root ("oracles/tests/..."), relative
# to the file ("../../oracles/..."); and a production file never includes a test header, even
# one of a module it may depend on.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/planted_root_form.cpp "#include \"oracles/tests/test_laws.hpp\"\n")
add_test(NAME unit:dependency-direction-catches-a-root-form-include
         COMMAND ${CMAKE_COMMAND} ${demkit_graph_args} -DPLANT_FILE=${CMAKE_CURRENT_BINARY_DIR}/planted_root_form.cpp
                 -DPLANT_AS=reference/solver/planted.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/dependency_direction.cmake)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/planted_relative.cpp
     "#include \"../../oracles/include/demkit/oracles/law.hpp\"\n")
add_test(NAME unit:dependency-direction-catches-a-relative-include
         COMMAND ${CMAKE_COMMAND} ${demkit_graph_args} -DPLANT_FILE=${CMAKE_CURRENT_BINARY_DIR}/planted_relative.cpp
                 -DPLANT_AS=reference/solver/planted.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/dependency_direction.cmake)
add_test(NAME unit:dependency-direction-catches-a-test-header
         COMMAND ${CMAKE_COMMAND} ${demkit_graph_args} -DPLANT_FILE=${CMAKE_CURRENT_BINARY_DIR}/planted_root_form.cpp
                 -DPLANT_AS=verify/planted.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/dependency_direction.cmake)
# The solver's boundary: the step reaches the engine only through its interface headers, and the
# contact laws include nothing of the solver.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/planted_engine.cpp "#include \"reference/solver/engine/simd_dispatch.hpp\"\n")
add_test(NAME unit:dependency-direction-catches-an-engine-internal
         COMMAND ${CMAKE_COMMAND} ${demkit_graph_args} -DPLANT_FILE=${CMAKE_CURRENT_BINARY_DIR}/planted_engine.cpp
                 -DPLANT_AS=reference/solver/planted.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/dependency_direction.cmake)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/planted_law.hpp "#include \"reference/solver/solver.hpp\"\n")
add_test(NAME unit:dependency-direction-catches-a-law-reaching-the-solver
         COMMAND ${CMAKE_COMMAND} ${demkit_graph_args} -DPLANT_FILE=${CMAKE_CURRENT_BINARY_DIR}/planted_law.hpp
                 -DPLANT_AS=reference/contact/planted.hpp -P ${CMAKE_CURRENT_SOURCE_DIR}/dependency_direction.cmake)
set_tests_properties(unit:dependency-direction unit:dependency-direction-catches-an-include
                     unit:dependency-direction-catches-a-link unit:dependency-direction-catches-a-root-form-include
                     unit:dependency-direction-catches-a-relative-include
                     unit:dependency-direction-catches-a-test-header
                     unit:dependency-direction-catches-an-engine-internal
                     unit:dependency-direction-catches-a-law-reaching-the-solver PROPERTIES LABELS "unit")
# Each self-test passes only on the message of its own planted violation (exit code ignored).
set_tests_properties(unit:dependency-direction-catches-an-include PROPERTIES PASS_REGULAR_EXPRESSION
                     "reference/solver/planted.cpp \\(core\\) includes reference/scene/scene.hpp \\(scene\\)")
set_tests_properties(unit:dependency-direction-catches-a-link PROPERTIES PASS_REGULAR_EXPRESSION
                     "target demkit_reference links json")
set_tests_properties(unit:dependency-direction-catches-a-root-form-include PROPERTIES PASS_REGULAR_EXPRESSION
                     "reference/solver/planted.cpp \\(core\\) includes oracles/tests/test_laws.hpp \\(oracles\\)")
set_tests_properties(unit:dependency-direction-catches-a-relative-include PROPERTIES PASS_REGULAR_EXPRESSION
                     "reference/solver/planted.cpp \\(core\\) includes ../../oracles/include/demkit/oracles/law.hpp \\(oracles\\)")
set_tests_properties(unit:dependency-direction-catches-a-test-header PROPERTIES PASS_REGULAR_EXPRESSION
                     "verify/planted.cpp \\(verify\\) includes the test header oracles/tests/test_laws.hpp")
set_tests_properties(unit:dependency-direction-catches-an-engine-internal PROPERTIES PASS_REGULAR_EXPRESSION
                     "reference/solver/planted.cpp \\(core\\) includes reference/solver/engine/simd_dispatch.hpp \\(engine\\)")
set_tests_properties(unit:dependency-direction-catches-a-law-reaching-the-solver PROPERTIES PASS_REGULAR_EXPRESSION
                     "reference/contact/planted.hpp \\(contact\\) includes reference/solver/solver.hpp \\(core\\)")

# The bad-input catalogue (tests/bad_input/catalogue.txt): exit 2, one stderr line, no stdout,
# no file left behind, for every parser and flag; fuzz crashes become entries once fixed.
add_test(NAME cli:bad-input
         COMMAND ${CMAKE_COMMAND} -DDEMKIT=$<TARGET_FILE:demkit> -DPLUGIN=$<TARGET_FILE:demkit_plugin_eepa_correct>
                 -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/bad_input -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bad_input
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_catalogue.cmake)
set_tests_properties(cli:bad-input PROPERTIES LABELS "unit")
# Formatting: every C/C++ file the project owns follows .clang-format (Debian's clang-format 14;
# fix with `clang-format-14 -i FILE`). Versions format differently, so only 14 is accepted.
find_program(DEMKIT_CLANG_FORMAT NAMES clang-format-14)
if(DEMKIT_CLANG_FORMAT)
  add_test(NAME unit:format
           COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DCLANG_FORMAT=${DEMKIT_CLANG_FORMAT}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/format_check.cmake)
else()
  add_test(NAME unit:format COMMAND ${CMAKE_COMMAND} -E echo "clang-format-14 not found: apt-get install clang-format-14")
  set_tests_properties(unit:format PROPERTIES WILL_FAIL TRUE)
endif()
set_tests_properties(unit:format PROPERTIES LABELS "unit")
add_subdirectory(mutation)

# The README's main command on a scratch copy of the tracked tree (tests/kit_run.sh): `./kit run`
# must exit 0 and write its report. It reuses this build (nothing is rebuilt) and runs every
# single and scene case once, so it takes about a minute.
add_test(NAME kit:run COMMAND ${PROJECT_SOURCE_DIR}/tests/kit_run.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                              ${CMAKE_CURRENT_BINARY_DIR}/kit_run)
set_tests_properties(kit:run PROPERTIES LABELS "unit" PROCESSORS 2)

# reports/flow-function.md is what make_report.py makes of the committed runs and of the report's
# data (studies/paper/figures.json, key flow_function_report); the paper's numbers come from that
# file and a bad one is refused (reports/flow-function/test_report.py). ~15 s.
add_test(NAME report:flow-function
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/reports/flow-function/test_report.py
                 ${CMAKE_CURRENT_BINARY_DIR}/report_flow_function)
set_tests_properties(report:flow-function PROPERTIES LABELS "unit" SKIP_RETURN_CODE 77)
