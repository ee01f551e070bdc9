# The dependency graph of the tree (docs/architecture.md), checked on sources and targets:
#   which directory may include which, and which library target may link which.
# Run as: cmake -DROOT=<source dir> -DLINKS=<target>=<a>,<b>|... [-DPLANT_FILE=f -DPLANT_AS=rel]
#   [-DPLANT_LINK=<target>=<lib>] -P dependency_direction.cmake
# PLANT_*: the self-tests add one violation (a file read as if it lived at PLANT_AS, or one more
# link) and expect the check to fail.
#
# Nodes. A source file belongs to the node of its directory; an include "x/..." names the node of
# the header. Everything a node may include (itself always):
cmake_policy(SET CMP0057 NEW)  # if(IN_LIST)
# reference/ is four nodes: contact/ (the laws and contact kinematics: a leaf), the core (the rest,
# with the step, reference/solver/solver.*), and the solver's engine (reference/solver/engine/:
# the passes, their kernels and the threads), which the rest of the tree reaches only through the
# engine's interface headers (node engine_api, listed here). Test code may reach into the engine
# wherever it may include engine_api (tests check the engine's internals).
set(ENGINE_API reference/solver/engine/team.hpp reference/solver/engine/pair_pass.hpp
               reference/solver/engine/wall_pass.hpp reference/solver/engine/body_pass.hpp)
set(ALLOW_contact "")                                     # Eigen only: never the solver
set(ALLOW_core "contact;engine_api")                      # reference/ core: Eigen, OpenMP, GSL
set(ALLOW_engine_api "core;contact;engine")               # the engine's interface headers
set(ALLOW_engine "core;contact;engine_api")               # the engine's internals
set(ALLOW_scene "core;contact;input;json")                # reference/scene
set(ALLOW_input "json")                                   # strict input, nlohmann-json
set(ALLOW_input_oracles "input;oracles;json")             # input/oracle_law: LawBlock -> oracles
set(ALLOW_oracles "")                                     # GSL, Boost.Odeint, Eigen
set(ALLOW_include "")                                     # the C plug-in ABI
set(ALLOW_plugins "include")                              # plain C plug-ins
set(ALLOW_verify "oracles;input;input_oracles;include;json")
set(ALLOW_cases "scene;core;contact;oracles;input;input_oracles;json")
set(ALLOW_bench "core;contact;scene;oracles;input;json")
set(ALLOW_examples "oracles;include")                     # the installed package's consumer
set(ALLOW_fuzz "core;contact;scene;cases;input;input_oracles;oracles;verify;json")  # a leaf, like cli
set(ALLOW_cli "core;contact;scene;oracles;input;input_oracles;include;verify;cases;bench;json")
# Library targets and the project libraries each may link (external ones are not restricted,
# except nlohmann_json, which is the json node):
set(LINK_demkit_input "json")
set(LINK_demkit_input_oracles "demkit_input;demkit_oracles")
set(LINK_demkit_oracles "")
set(LINK_demkit_reference "")
set(LINK_demkit_scene "demkit_reference;demkit_input")
set(LINK_demkit_verify "demkit_oracles;demkit_input;demkit_input_oracles")
set(LINK_demkit_cases "demkit_scene;demkit_reference;demkit_oracles;demkit_input;demkit_input_oracles")
set(LINK_demkit "demkit_cases;demkit_verify;demkit_scene;demkit_reference;demkit_oracles;demkit_input;demkit_input_oracles")

# reference/scene/, reference/contact/, reference/solver/engine/, the rest of reference/ and
# input/oracle_law.* name the same node whether the path is a file's (relative to ROOT) or an
# include's.
function(node_of_shared path out)
  if(path MATCHES "^reference/scene/")
    set(n scene)
  elseif(path MATCHES "^reference/contact/")
    set(n contact)
  elseif(path MATCHES "^reference/solver/engine/")
    if(path IN_LIST ENGINE_API)
      set(n engine_api)
    else()
      set(n engine)
    endif()
  elseif(path MATCHES "^reference/")
    set(n core)
  elseif(path MATCHES "^input/oracle_law\\.")
    set(n input_oracles)
  else()
    set(n "")
  endif()
  set(${out} "${n}" PARENT_SCOPE)
endfunction()

function(node_of_file rel out)
  node_of_shared("${rel}" n)
  if(n STREQUAL "" AND rel MATCHES "^(input|oracles|include|plugins|verify|cases|bench|examples|fuzz|cli)/")
    string(REGEX REPLACE "/.*" "" n "${rel}")
  endif()
  set(${out} "${n}" PARENT_SCOPE)
endfunction()

function(node_of_include inc out)
  node_of_shared("${inc}" n)
  if(inc MATCHES "^nlohmann/")
    set(n json)
  elseif(inc MATCHES "^demkit/oracles/")
    set(n oracles)
  elseif(inc MATCHES "^demkit/contact_plugin\\.h$")
    set(n include)
  elseif(n STREQUAL "" AND inc MATCHES "^(input|verify|cases|bench|cli|fuzz)/")
    string(REGEX REPLACE "/.*" "" n "${inc}")
  endif()
  set(${out} "${n}" PARENT_SCOPE)  # "": the standard library, third-party or relative headers
endfunction()

# The project file an include names, relative to ROOT ("" when none): the include's path looked up
# from the including file's directory upwards to ROOT, as the compiler's -I list does (the file's
# own directory, oracles/src, the source root, ...). Every form resolves the same way: "x.hpp"
# next to the file, "detail/x.hpp" below a parent, "../mutants/x.h", "oracles/tests/x.hpp" and
# "reference/..." from the root. (Only the installed-style "demkit/..." paths are not found so and
# are named by node_of_include.)
function(resolve_include rel inc out)
  get_filename_component(dir "${rel}" DIRECTORY)
  set(found "")
  foreach(depth RANGE 64)  # up to the root, one directory a round
    if(dir STREQUAL "")
      set(candidate "${ROOT}/${inc}")
    else()
      set(candidate "${ROOT}/${dir}/${inc}")
    endif()
    if(EXISTS "${candidate}" AND NOT IS_DIRECTORY "${candidate}")
      get_filename_component(candidate "${candidate}" ABSOLUTE)
      file(RELATIVE_PATH found "${ROOT}" "${candidate}")
      break()
    endif()
    if(dir STREQUAL "")
      break()
    endif()
    get_filename_component(dir "${dir}" DIRECTORY)
  endforeach()
  set(${out} "${found}" PARENT_SCOPE)
endfunction()

# Test code: a file below a tests/ directory, or a test_*.cpp / cases/hard/ test source.
function(is_test_code path out)
  if(path MATCHES "(^|/)tests/" OR path MATCHES "(^|/)test_[^/]*$" OR path MATCHES "^cases/hard/")
    set(${out} TRUE PARENT_SCOPE)
  else()
    set(${out} FALSE PARENT_SCOPE)
  endif()
endfunction()

set(bad "")
# A violation `what` unless the value of `var` is in the list named `allowed`.
macro(require_in var allowed what)
  if(NOT ${var} IN_LIST ${allowed})
    list(APPEND bad "${what}")
  endif()
endmacro()
file(GLOB_RECURSE files RELATIVE ${ROOT} ${ROOT}/*.c ${ROOT}/*.h ${ROOT}/*.cpp ${ROOT}/*.hpp)
list(FILTER files EXCLUDE REGEX "^(build|\\.git)[^/]*/")
set(pairs "")
foreach(rel IN LISTS files)
  list(APPEND pairs "${ROOT}/${rel}>${rel}")
endforeach()
if(PLANT_FILE)
  list(APPEND pairs "${PLANT_FILE}>${PLANT_AS}")
endif()
set(n_files 0)
foreach(p IN LISTS pairs)
  string(REPLACE ">" ";" p "${p}")
  list(GET p 0 path)
  list(GET p 1 rel)
  node_of_file("${rel}" from)
  if(from STREQUAL "")
    list(APPEND bad "${rel}: a source directory outside the graph (add it to tests/dependency_direction.cmake and docs/architecture.md)")
    continue()
  endif()
  math(EXPR n_files "${n_files} + 1")
  file(STRINGS ${path} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
  foreach(l IN LISTS lines)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]*)[>\"].*" "\\1" inc "${l}")
    resolve_include("${rel}" "${inc}" target)
    if(target MATCHES "^\\.\\./")
      list(APPEND bad "${rel} includes ${inc}, which is outside the source tree")
      continue()
    elseif(NOT target STREQUAL "")
      node_of_file("${target}" to)
      # Test headers serve tests only (a module's tests may reuse those of a module it depends on).
      is_test_code("${target}" target_is_test)
      is_test_code("${rel}" rel_is_test)
      if(target_is_test AND NOT rel_is_test)
        list(APPEND bad "${rel} (${from}) includes the test header ${inc} (${target})")
      endif()
    else()
      node_of_include("${inc}" to)
      if(to STREQUAL "" AND l MATCHES "include[ \t]*\"")
        list(APPEND bad "${rel} includes \"${inc}\", which names no file of the tree (a third-party header is written <...>)")
      endif()
    endif()
    if(to STREQUAL "" OR to STREQUAL from)
      continue()
    endif()
    if(to STREQUAL "engine" AND "engine_api" IN_LIST ALLOW_${from})
      is_test_code("${rel}" rel_is_test)
      if(rel_is_test)
        continue()  # a test of the engine's internals
      endif()
    endif()
    require_in(to ALLOW_${from} "${rel} (${from}) includes ${inc} (${to})")
  endforeach()
endforeach()
if(n_files LESS 150)
  list(APPEND bad "only ${n_files} source files scanned below ${ROOT}: the glob is wrong")
endif()

# Links: LINKS is "target=a,b,c|target2=..." from the targets' LINK_LIBRARIES.
string(REPLACE "|" ";" links "${LINKS}")
if(PLANT_LINK)
  list(APPEND links "${PLANT_LINK}")
endif()
set(seen "")
foreach(entry IN LISTS links)
  string(REGEX REPLACE "=.*" "" target "${entry}")
  string(REGEX REPLACE "^[^=]*=" "" libs "${entry}")
  string(REPLACE "," ";" libs "${libs}")
  list(APPEND seen ${target})
  foreach(lib IN LISTS libs)
    string(REGEX REPLACE "^demkit::" "demkit_" lib "${lib}")
    if(lib MATCHES "nlohmann_json")
      set(lib json)
    elseif(NOT lib MATCHES "^demkit")
      continue()
    endif()
    require_in(lib LINK_${target} "target ${target} links ${lib}")
  endforeach()
endforeach()
foreach(t demkit_input demkit_input_oracles demkit_oracles demkit_reference demkit_scene demkit_verify demkit_cases demkit)
  if(NOT t IN_LIST seen)
    list(APPEND bad "no link list for target ${t}")
  endif()
endforeach()

if(bad)
  list(JOIN bad "\n  " text)
  message(FATAL_ERROR "dependency direction violated:\n  ${text}")
endif()
message(STATUS "dependency direction: ${n_files} files and ${LINKS} as intended")
