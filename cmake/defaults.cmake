# Usage requirements of the project's own code, as INTERFACE targets instead of global flags, so that
# third-party sources compiled here (the ImGui backends, cmake/imgui.cmake) keep their own warnings.
#
#   qs_glm       glm with the project's conventions: Vulkan's [0,1] clip depth and radians. Use it, never
#                glm::glm, wherever glm is a dependency: a file compiled without these defines would get
#                another glm::perspective (a silent ODR and behaviour difference). qs_math links it PUBLIC.
#   qs_defaults  what every target built from the project's sources compiles with: warnings (-Werror
#                with QS_WERROR) and the GLM conventions. Link it PRIVATE; qs_check_defaults() below
#                fails the configure step for a target that does not.
add_library(qs_glm INTERFACE)
target_link_libraries(qs_glm INTERFACE glm::glm)
target_compile_definitions(qs_glm INTERFACE GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)

add_library(qs_defaults INTERFACE)
target_compile_options(qs_defaults INTERFACE -Wall -Wextra $<$<BOOL:${QS_WERROR}>:-Werror>)
target_link_libraries(qs_defaults INTERFACE qs_glm)

# Targets built from third-party sources: they must not get our warnings (qs_fuzz_third_party: the
# tinygltf/tinyobjloader/stb implementations compiled with the fuzz instrumentation, tests/fuzz).
set(QS_THIRD_PARTY_TARGETS qs_imgui qs_fuzz_third_party)

# Appends to `out` every target defined in `dir` and the directories below it.
function(qs_collect_targets dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub ${subdirs})
    qs_collect_targets(${sub} sub_targets)
    list(APPEND targets ${sub_targets})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

# Call once, after every add_subdirectory: each target that compiles sources and is not listed above
# must link qs_defaults.
function(qs_check_defaults)
  qs_collect_targets(${PROJECT_SOURCE_DIR} targets)
  set(missing "")
  foreach(t ${targets})
    get_target_property(type ${t} TYPE)
    if(NOT type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY)$"
       OR t IN_LIST QS_THIRD_PARTY_TARGETS)
      continue()
    endif()
    get_target_property(libs ${t} LINK_LIBRARIES)
    if(NOT "qs_defaults" IN_LIST libs)
      list(APPEND missing ${t})
    endif()
  endforeach()
  if(missing)
    list(JOIN missing ", " names)
    message(FATAL_ERROR "These targets do not link qs_defaults (warnings, GLM conventions): ${names}. "
                        "Add `target_link_libraries(<target> PRIVATE qs_defaults)` (cmake/defaults.cmake).")
  endif()
endfunction()
