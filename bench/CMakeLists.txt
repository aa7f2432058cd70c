file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE qs_anim benchmark::benchmark)
endforeach()
# anim_bench also measures the window's own per-frame call (app core) on the shipped clip.
target_link_libraries(anim_bench PRIVATE qs_app_core)
target_compile_definitions(anim_bench PRIVATE QS_SKULL_JSON="${PROJECT_SOURCE_DIR}/assets/animations/skull.json")
