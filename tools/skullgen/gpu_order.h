// GPU-friendly order for the finished skull (meshoptimizer; deterministic: no threads, no randomness).
#pragma once

#include "trimesh.h"

namespace qs::skullgen {

// Reorders the triangles for the post-transform vertex cache (meshopt_optimizeVertexCache), then the
// vertices into first-use order for fetch locality (meshopt_optimizeVertexFetch). Same triangles,
// same vertices; only their order changes.
void order_for_gpu(TriMesh& mesh);

}  // namespace qs::skullgen
