# Dear ImGui for the desktop demo's overlay: Debian's libimgui-dev ships the core as a shared library
# (pkg-config `imgui`) but its GLFW and Vulkan backends only as example sources under
# /usr/share/doc/libimgui-dev/examples/backends/. We compile those two into a static library,
# qs_imgui. Debian may gzip files under /usr/share/doc, so a .cpp.gz is decompressed into the build
# tree at configure time.

set(QS_IMGUI_BACKENDS_DIR /usr/share/doc/libimgui-dev/examples/backends
    CACHE PATH "Where libimgui-dev's backend sources are")
set(qs_imgui_srcs "")
foreach(backend imgui_impl_glfw imgui_impl_vulkan)
  set(plain ${QS_IMGUI_BACKENDS_DIR}/${backend}.cpp)
  set(gz ${plain}.gz)
  if(EXISTS ${plain})
    list(APPEND qs_imgui_srcs ${plain})
  elseif(EXISTS ${gz})
    set(out ${CMAKE_BINARY_DIR}/imgui_backends/${backend}.cpp)
    file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/imgui_backends)
    execute_process(COMMAND gzip -dc ${gz} OUTPUT_FILE ${out}.tmp RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "cannot decompress ${gz}")
    endif()
    # Only a changed source gets a new mtime: every re-configure (tools/test.sh runs one each time)
    # would otherwise rebuild the backends.
    file(COPY_FILE ${out}.tmp ${out} ONLY_IF_DIFFERENT)
    file(REMOVE ${out}.tmp)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${gz})
    list(APPEND qs_imgui_srcs ${out})
  else()
    message(FATAL_ERROR "ImGui backend ${backend}.cpp not found in ${QS_IMGUI_BACKENDS_DIR} "
                        "(install libimgui-dev)")
  endif()
endforeach()

add_library(qs_imgui STATIC ${qs_imgui_srcs})
# The backend headers live in /usr/include/imgui/backends; the sources include them by bare name.
target_include_directories(qs_imgui PUBLIC ${IMGUI_INCLUDE_DIRS} ${IMGUI_INCLUDEDIR}/backends)
target_link_libraries(qs_imgui PUBLIC PkgConfig::IMGUI glfw Vulkan::Vulkan)
# Third-party code: it does not link qs_defaults, so our -Wall -Wextra -Werror never reach it.

# Only the window uses the backends (src/app/window/overlay*.cpp). The media layer uses only ImGui's
# built-in font, rasterised on the CPU, to label images (src/media/text_stamp.cpp).
if(TARGET quatskull)
  target_link_libraries(quatskull PRIVATE qs_imgui)
endif()
