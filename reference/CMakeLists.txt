# demkit_reference: the solver core (contact, single, body, integrate, neighbor, walls, solver,
# io, protocol): Eigen and OpenMP, no JSON, never oracles/ (tests/dependency_direction.cmake checks it).
add_library(demkit_reference STATIC)
add_library(demkit::reference ALIAS demkit_reference)
target_include_directories(demkit_reference PUBLIC ${PROJECT_SOURCE_DIR})
# GSL: adaptive quadrature of the paired particle's closed-form mass properties (body/clump.cpp).
target_link_libraries(demkit_reference PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE GSL::gsl)

# Each area adds its sources with target_sources() and its tests (label `unit`).
foreach(area contact single body integrate neighbor walls solver io protocol)
  add_subdirectory(${area})
endforeach()

# demkit_scene: the layer above the core that reads JSON (through input/): scene -> DemSystem,
# generators, the scene runner. Defined in scene/.
add_subdirectory(scene)
