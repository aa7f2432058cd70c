// The fuzz build compiles tinygltf's and tinyobjloader's implementations from Debian's headers here,
// with the same instrumentation as the project's code, and links these objects into each target:
// definitions in the executable take precedence over libtinygltf.so / libtinyobjloader.so, so
// libFuzzer sees their coverage and the sanitizers check their memory.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>

#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
