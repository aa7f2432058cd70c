# Google Benchmark programs, one executable per source.
foreach(name anim_bench)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE qs_defaults qs_anim benchmark::benchmark)
endforeach()
