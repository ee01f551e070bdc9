# demkit_scene (reference/scene): JSON scene -> DemSystem (strict reading through input/ and its
# ObjectReader), the generators, and the scene runner (fixed-body velocity programs, CSV/VTK
# outputs, observation helpers). The solver core below it never sees JSON.
add_library(demkit_scene STATIC scene.cpp scene_run.cpp law_params.cpp read_common.cpp
                                read_bodies.cpp generator.cpp read_walls.cpp read_materials.cpp
                                read_outputs.cpp)
add_library(demkit::scene ALIAS demkit_scene)
target_link_libraries(demkit_scene PUBLIC demkit_reference demkit_input)

add_executable(test_ref_scene tests/test_scene.cpp)
target_link_libraries(test_ref_scene PRIVATE demkit_scene GTest::gtest_main)
target_compile_definitions(test_ref_scene PRIVATE DEMKIT_TMP="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(test_ref_scene PROPERTIES LABELS unit)
