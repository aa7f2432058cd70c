# Google Benchmark programs, one executable per source.
foreach(name anim_bench)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE qs_defaults qs_anim benchmark::benchmark)
endforeach()
# skeleton_bench: a 58-joint skeleton per frame (sample, compose, palette) against the book's way.
add_executable(skeleton_bench skeleton_bench.cpp)
target_link_libraries(skeleton_bench PRIVATE qs_defaults qs_anim benchmark::benchmark)
# io_bench: the keyframes reader on the inputs whose speed the tests no longer time.
add_executable(io_bench io_bench.cpp)
target_link_libraries(io_bench PRIVATE qs_defaults qs_io benchmark::benchmark)
# anim_bench also measures the window's own per-frame call (app core) on the shipped clip.
target_link_libraries(anim_bench PRIVATE qs_app_core)
target_compile_definitions(anim_bench PRIVATE QS_SKULL_JSON="${PROJECT_SOURCE_DIR}/assets/animations/skull.json")
# media_bench: run-only deflate against libdeflate level 1 on the filtered rows of golden frames.
add_executable(media_bench media_bench.cpp)
target_link_libraries(media_bench PRIVATE qs_defaults qs_media qs_assets PkgConfig::DEFLATE benchmark::benchmark)
target_compile_definitions(media_bench PRIVATE
                           QS_BENCH_FRAME_DIR="${PROJECT_SOURCE_DIR}/tests/golden/lvp-mesa22.3.6-llvm15")
# cull_bench: the compare grid's per-cell triangle cull on the shipped skull (render/cell_cull.h).
add_executable(cull_bench cull_bench.cpp)
target_link_libraries(cull_bench PRIVATE qs_defaults qs_app_core benchmark::benchmark)
target_compile_definitions(cull_bench PRIVATE QS_SKULL_GLB="${PROJECT_SOURCE_DIR}/assets/models/skull.glb"
                                              QS_SKULL_JSON="${PROJECT_SOURCE_DIR}/assets/animations/skull.json")
