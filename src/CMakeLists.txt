# One static library per layer; dependencies go one way: base <- math <- anim <- io/assets <- gpu/render <- app.
# Sources are globbed per layer so each layer's files can be added without touching this file.
function(qs_layer name)
  cmake_parse_arguments(L "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(srcs)
    add_library(qs_${name} STATIC ${srcs})
  else()
    add_library(qs_${name} INTERFACE)
  endif()
  get_target_property(type qs_${name} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(qs_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(qs_${name} INTERFACE ${L_DEPS})
  else()
    target_include_directories(qs_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(qs_${name} PUBLIC ${L_DEPS})
  endif()
endfunction()

qs_layer(base)
qs_layer(math DEPS glm::glm)
qs_layer(anim DEPS qs_math)
qs_layer(io DEPS qs_anim qs_base)
qs_layer(assets DEPS qs_base qs_math qs_anim TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader PkgConfig::SPNG)
qs_layer(gpu DEPS qs_math Vulkan::Vulkan)
qs_layer(render DEPS qs_gpu qs_assets qs_anim PkgConfig::SPNG Threads::Threads)

file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(quatskull ${app_srcs})
target_include_directories(quatskull PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quatskull PRIVATE qs_io qs_render qs_anim CLI11::CLI11 glfw)
target_compile_definitions(quatskull PRIVATE
  QS_VERSION="${PROJECT_VERSION}"
  QS_DATA_DIR_NAME="${QS_DATA_DIR_NAME}")
# The executable lives in build/bin so that ../share/quatskull is its data both in the build
# tree and after install.
set_target_properties(quatskull PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS quatskull RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Make build/share/quatskull/assets point at the source assets so edits are picked up at once.
file(MAKE_DIRECTORY ${QS_BUILD_DATA_DIR})
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/assets ${QS_BUILD_DATA_DIR}/assets SYMBOLIC)
