# Procedural scene textures. The PNGs are committed under assets/textures; `cmake --build <dir>
# --target regen_textures` rewrites them, and tests/assets checks they are byte-identical to fresh output.
add_library(qs_texgen STATIC noise.cpp textures.cpp bricks.cpp stone.cpp tile.cpp)
target_include_directories(qs_texgen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(qs_texgen PUBLIC qs_assets PRIVATE qs_defaults)

add_executable(texgen main.cpp)
target_link_libraries(texgen PRIVATE qs_defaults qs_texgen)

add_custom_target(regen_textures
  COMMAND texgen ${PROJECT_SOURCE_DIR}/assets/textures
  DEPENDS texgen
  COMMENT "Regenerating assets/textures/*.png"
  VERBATIM)
