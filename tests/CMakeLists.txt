# Each subfolder with a CMakeLists.txt is one suite (math, anim, io, assets, golden, cli, ...).
include(GoogleTest)
# The lavapipe ICD that every test that touches Vulkan is pinned to.
set(QS_LVP_ICD /usr/share/vulkan/icd.d/lvp_icd.x86_64.json CACHE FILEPATH "lavapipe ICD json")
# QS_TEST_SUITES (e.g. "math;anim") builds only those suites; empty = all.
set(QS_TEST_SUITES "" CACHE STRING "Only these test suites (folder names); empty = all")
file(GLOB suite_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${suite_dirs})
  get_filename_component(suite ${d} NAME)
  if(QS_TEST_SUITES AND NOT suite IN_LIST QS_TEST_SUITES)
    continue()
  endif()
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
