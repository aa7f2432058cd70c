# GLSL -> SPIR-V with glslangValidator at build time; outputs go to build/share/quatskull/shaders.
file(GLOB shader_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag
     ${CMAKE_CURRENT_SOURCE_DIR}/*.comp)
file(GLOB shader_includes CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl)
set(spv_dir ${QS_BUILD_DATA_DIR}/shaders)
set(spv_files)
foreach(src ${shader_srcs})
  get_filename_component(name ${src} NAME)
  set(out ${spv_dir}/${name}.spv)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${spv_dir}
    COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.3 -I${CMAKE_CURRENT_SOURCE_DIR} -o ${out} ${src}
    DEPENDS ${src} ${shader_includes}
    COMMENT "glslangValidator ${name}"
    VERBATIM)
  list(APPEND spv_files ${out})
endforeach()
add_custom_target(qs_shaders ALL DEPENDS ${spv_files})
if(TARGET quatskull)
  add_dependencies(quatskull qs_shaders)
endif()
install(DIRECTORY ${spv_dir} DESTINATION ${QS_DATA_DIR_NAME} OPTIONAL)
