# Asset generators, one subfolder each.
add_subdirectory(skullgen)
add_subdirectory(texgen)
