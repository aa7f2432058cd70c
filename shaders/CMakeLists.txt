# GLSL -> SPIR-V with glslangValidator at build time; outputs go to build/share/quatskull/shaders.
# glslangValidator writes a depfile listing the files each shader #includes (scene_common.glsl), so
# editing an include rebuilds every shader that uses it.
set(shader_srcs scene.vert scene.frag scene_skinned.vert)
set(spv_dir ${QS_BUILD_DATA_DIR}/shaders)
set(spv_files)
foreach(name ${shader_srcs})
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/${name})
  set(out ${spv_dir}/${name}.spv)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${spv_dir}
    COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.3 -I${CMAKE_CURRENT_SOURCE_DIR}
            --depfile ${CMAKE_CURRENT_BINARY_DIR}/${name}.d -o ${out} ${src}
    MAIN_DEPENDENCY ${src}
    DEPFILE ${CMAKE_CURRENT_BINARY_DIR}/${name}.d
    COMMENT "glslangValidator ${name}"
    VERBATIM)
  list(APPEND spv_files ${out})
endforeach()
add_custom_target(qs_shaders ALL DEPENDS ${spv_files})
if(TARGET quatskull)
  add_dependencies(quatskull qs_shaders)
endif()
install(DIRECTORY ${spv_dir} DESTINATION ${QS_DATA_DIR_NAME} OPTIONAL)
