# skullgen: the project's own procedural skull. `cmake --build <dir> --target regen_skull` rewrites
# the committed assets/models/skull.glb; tests/skullgen checks the committed file matches.
add_executable(skullgen
  main.cpp
  mc_table.cpp
  marching_cubes.cpp
  mesh_ops.cpp
  skull_sdf.cpp
  teeth.cpp
  glb_writer.cpp
  gpu_order.cpp
  preview.cpp)
find_package(meshoptimizer REQUIRED)
target_link_libraries(skullgen PRIVATE qs_defaults qs_base qs_assets qs_glm meshoptimizer::meshoptimizer)
set_target_properties(skullgen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_custom_target(regen_skull
  COMMAND skullgen ${PROJECT_SOURCE_DIR}/assets/models/skull.glb
  COMMENT "Regenerating assets/models/skull.glb"
  VERBATIM)
