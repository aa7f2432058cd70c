# gpu layer tests. handle_test needs no Vulkan device (label unit: fake destroy functions);
# vk_check_test provokes real failures on lavapipe (label render, pinned to the lavapipe ICD) and
# checks result names against the C names in this machine's vulkan_core.h.
add_executable(gpu_handle_tests handle_test.cpp)
target_link_libraries(gpu_handle_tests PRIVATE qs_defaults qs_gpu GTest::gtest_main)
gtest_discover_tests(gpu_handle_tests PROPERTIES LABELS unit)

find_file(QS_VULKAN_CORE_H vulkan/vulkan_core.h HINTS ${Vulkan_INCLUDE_DIRS} REQUIRED)
add_executable(gpu_vk_check_tests vk_check_test.cpp)
target_link_libraries(gpu_vk_check_tests PRIVATE qs_defaults qs_gpu GTest::gtest_main)
target_compile_definitions(gpu_vk_check_tests PRIVATE QS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           QS_VULKAN_CORE_H="${QS_VULKAN_CORE_H}")
gtest_discover_tests(gpu_vk_check_tests PROPERTIES LABELS render
                     ENVIRONMENT "VK_DRIVER_FILES=${QS_LVP_ICD};VK_ICD_FILENAMES=${QS_LVP_ICD}")

# Sub-range placement is pure logic (label unit); the allocator itself runs on lavapipe (label render).
add_executable(gpu_suballoc_tests suballoc_test.cpp)
target_link_libraries(gpu_suballoc_tests PRIVATE qs_defaults qs_gpu GTest::gtest_main)
gtest_discover_tests(gpu_suballoc_tests PROPERTIES LABELS unit)

add_executable(gpu_allocator_tests allocator_test.cpp)
target_link_libraries(gpu_allocator_tests PRIVATE qs_defaults qs_gpu GTest::gtest_main)
gtest_discover_tests(gpu_allocator_tests PROPERTIES LABELS render
                     ENVIRONMENT "VK_DRIVER_FILES=${QS_LVP_ICD};VK_ICD_FILENAMES=${QS_LVP_ICD}")
