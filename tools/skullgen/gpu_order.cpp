#include "gpu_order.h"

#include <cstdint>
#include <utility>
#include <vector>

#include <meshoptimizer.h>

namespace qs::skullgen {

void order_for_gpu(TriMesh& mesh) {
  const std::size_t nv = mesh.positions.size();
  std::vector<std::uint32_t> cached(mesh.indices.size());
  meshopt_optimizeVertexCache(cached.data(), mesh.indices.data(), mesh.indices.size(), nv);
  struct Vertex {
    glm::vec3 p, n;
  };
  std::vector<Vertex> in(nv), out(nv);
  for (std::size_t i = 0; i < nv; ++i) in[i] = {mesh.positions[i], mesh.normals[i]};
  const std::size_t used =
      meshopt_optimizeVertexFetch(out.data(), cached.data(), cached.size(), in.data(), nv, sizeof(Vertex));
  mesh.positions.resize(used);
  mesh.normals.resize(used);
  for (std::size_t i = 0; i < used; ++i) {
    mesh.positions[i] = out[i].p;
    mesh.normals[i] = out[i].n;
  }
  mesh.indices = std::move(cached);
}

}  // namespace qs::skullgen
