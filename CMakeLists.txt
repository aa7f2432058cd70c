cmake_minimum_required(VERSION 3.25)
project(quatskull VERSION 0.1.0 LANGUAGES CXX)

# Every knob that changes the build is an option here or a preset in CMakePresets.json.
option(QS_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(QS_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(QS_BUILD_TESTS "Build the test suites" ON)
option(QS_BUILD_BENCH "Build the Google Benchmark programs" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# Warnings and the GLM conventions are usage requirements (qs_defaults, qs_glm in cmake/defaults.cmake),
# linked by the project's own targets only. The sanitizers stay global: they must cover everything linked.
if(QS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(Vulkan REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # the overlay, and its font for image labels
# `render --out x.mp4/.webm/.gif`: FFmpeg's libraries (Debian's build links libx264 and libvpx).
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# Where the executable finds its data: next to itself in the build tree (build/share/quatskull),
# and ../share/quatskull after `cmake --install`. See src/app/core/paths.cpp.
set(QS_DATA_DIR_NAME "${CMAKE_INSTALL_DATADIR}/quatskull")
set(QS_BUILD_DATA_DIR "${CMAKE_BINARY_DIR}/${QS_DATA_DIR_NAME}")

include(cmake/defaults.cmake)

add_subdirectory(src)
include(cmake/imgui.cmake)  # the window's overlay; links into quatskull
add_subdirectory(shaders)
add_subdirectory(tools)

if(QS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(QS_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

install(DIRECTORY assets/ DESTINATION ${QS_DATA_DIR_NAME}/assets)
# The README, the licence and all of docs/ (pictures and demo clips included) side by side as in the
# source tree, so every link in them resolves after install (tools/check-links.py --installed checks it).
install(FILES README.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)

qs_check_defaults()
