# demkit_reference: the clean-room reference DEM solver. Never includes or links oracles/.
add_library(demkit_reference STATIC)
add_library(demkit::reference ALIAS demkit_reference)
target_include_directories(demkit_reference PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(demkit_reference PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE GSL::gsl)

# Each area adds its sources with target_sources() and its tests (label `unit`).
foreach(area contact single body integrate neighbor walls solver scene io protocol)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
