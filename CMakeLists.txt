cmake_minimum_required(VERSION 3.25)
project(demkit VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
# DEMKIT_NATIVE: tune for the build machine (-march=native). Measured option, off by default: it
# lets the compiler contract multiply-adds (FMA), so results differ in the last bits between the
# portable and the native build and between machines. Goldens and bitwise tests (BedChecksum) are
# defined on the portable build; the native build skips BedChecksum (README, "Build options").
option(DEMKIT_NATIVE "Compile with -march=native (results not bitwise portable)" OFF)
if(DEMKIT_NATIVE)
  add_compile_options(-march=native)
endif()
include(cmake/sanitize.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

enable_testing()
include(GoogleTest)

# Dependency direction (see ../shared/DESIGN.md):
#   reference/ and oracles/ never include or link each other;
#   input/ (parameter blocks, strict JSON/CSV input) is used by cases/, cli/ and reference/scene
#   (the scene loader reads with input's ObjectReader), never by oracles/. input comes first so
#   that its target exists when reference/scene links it.
foreach(dir input reference oracles plugins verify cases cli bench tests examples studies)
  add_subdirectory(${dir})
endforeach()
include(cmake/package.cmake)
if(DEMKIT_FUZZ)
  add_subdirectory(fuzz)
endif()
