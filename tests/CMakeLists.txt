# Each subfolder with a CMakeLists.txt is one suite (math, anim, io, assets, golden, cli, ...).
include(GoogleTest)
# The lavapipe ICD that every test that touches Vulkan is pinned to.
set(QS_LVP_ICD /usr/share/vulkan/icd.d/lvp_icd.x86_64.json CACHE FILEPATH "lavapipe ICD json")
file(GLOB suite_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${suite_dirs})
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
