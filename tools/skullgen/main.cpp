// skullgen: builds the default skull procedurally (SDF -> marching cubes -> .glb).
//   skullgen OUT.glb [--preview DIR]
// The output depends on nothing but this program: same bytes on every run and build type.
#include <chrono>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>

#include <glm/common.hpp>

#include "glb_writer.h"
#include "gpu_order.h"
#include "marching_cubes.h"
#include "mesh_ops.h"
#include "preview.h"
#include "skull_sdf.h"

namespace {

using namespace qs::skullgen;

// Voxel size: chosen so the mesh lands near the book's 31k vertices / 60k triangles.
constexpr float kVoxel = 0.1f;
// Pieces smaller than this are crumbs of features thinner than a voxel.
constexpr std::size_t kMinPieceTris = 200;

TriMesh mesh_part(const Field& f) {
  TriMesh m = drop_small_pieces(marching_cubes(sample(f, kBoundsLo, kBoundsHi, kVoxel)), kMinPieceTris);
  field_normals(m, f, 0.25f * kVoxel);
  if (const std::size_t left = fix_normals_against_winding(m))
    throw std::runtime_error(std::to_string(left) + " triangles wound against their normals");
  return m;
}

int usage() {
  std::fprintf(stderr, "usage: skullgen OUT.glb [--preview DIR]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out, preview;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--preview" && i + 1 < argc)
      preview = argv[++i];
    else if (!a.empty() && a[0] != '-' && out.empty())
      out = a;
    else
      return usage();
  }
  if (out.empty()) return usage();
  try {
    const auto t0 = std::chrono::steady_clock::now();
    TriMesh skull = mesh_part(cranium_sdf);
    const std::size_t cranium_pieces = count_pieces(skull);
    const TriMesh jaw = mesh_part(mandible_sdf);
    const std::size_t jaw_pieces = count_pieces(jaw);
    skull.append(jaw);
    order_for_gpu(skull);
    write_glb(out, skull);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    glm::vec3 lo = skull.positions[0], hi = lo;
    for (const auto& p : skull.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    std::fprintf(stderr,
                 "skullgen: %s: %zu vertices, %zu triangles, pieces %zu+%zu, "
                 "x [%.3f, %.3f] y [%.3f, %.3f] z [%.3f, %.3f], %.2f s\n",
                 out.c_str(), skull.positions.size(), skull.indices.size() / 3, cranium_pieces, jaw_pieces,
                 lo.x, hi.x, lo.y, hi.y, lo.z, hi.z, secs);
    if (!preview.empty()) write_previews(skull, preview);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skullgen: %s\n", e.what());
    return 1;
  }
  return 0;
}
