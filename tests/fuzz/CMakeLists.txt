# Fuzz targets (one per input parser). In the `fuzz` preset (clang-14, QS_FUZZ=ON) they are libFuzzer
# executables built with tinygltf and tinyobjloader instrumented too (tools/fuzz.sh runs them); in
# every other build they are replay programs that run once over their committed corpus, so each seed
# and each crash found so far is a regression test (label unit: also under ASan + UBSan).
option(QS_FUZZ "Build the fuzz targets for libFuzzer (needs clang and the fuzz preset's flags)" OFF)
set(qs_fuzz_targets json keyframes obj gltf glb gltf_anim gltf_skin skull_txt png png_encode)
set(qs_fuzz_libs_json qs_io)
set(qs_fuzz_libs_keyframes qs_io)
set(qs_fuzz_libs_obj qs_assets)
set(qs_fuzz_libs_gltf qs_assets)
set(qs_fuzz_libs_glb qs_assets)
set(qs_fuzz_libs_gltf_anim qs_assets qs_io)
# The skeleton jobs: qs_anim's, or tests/support's stand-in until the skeleton branch lands.
set(qs_fuzz_libs_gltf_skin qs_assets qs_anim qs_skeleton_local)
set(qs_fuzz_libs_skull_txt qs_assets)
set(qs_fuzz_libs_png qs_assets)
set(qs_fuzz_libs_png_encode qs_media qs_assets PkgConfig::DEFLATE)

if(QS_FUZZ)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
  add_library(qs_fuzz_third_party OBJECT third_party_impl.cpp)
  target_link_libraries(qs_fuzz_third_party PRIVATE PkgConfig::STB)
  add_custom_target(fuzz)
endif()

foreach(t ${qs_fuzz_targets})
  if(QS_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp $<TARGET_OBJECTS:qs_fuzz_third_party>)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${t} PRIVATE PkgConfig::STB)
    add_dependencies(fuzz fuzz_${t})
  else()
    add_executable(fuzz_${t} fuzz_${t}.cpp replay_main.cpp)
    add_test(NAME fuzz.replay_${t} COMMAND fuzz_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
    set_tests_properties(fuzz.replay_${t} PROPERTIES LABELS unit TIMEOUT 120)
  endif()
  target_include_directories(fuzz_${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/io)
  target_link_libraries(fuzz_${t} PRIVATE qs_defaults ${qs_fuzz_libs_${t}})
endforeach()
