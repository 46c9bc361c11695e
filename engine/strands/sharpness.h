#pragma once
// Per-vertex sharpness, supplement Eq. 3 (MODEL.md section 1, step 1):
//   S(v) = sum_{j=1..3} Var_i(n^i_j)
// the population variance of each coordinate of the unit normals n^i of the faces in v's
// one-ring, summed over the three coordinates.
#include <string>
#include <vector>

#include "scene/triangle_mesh.h"

namespace glow {

struct SurfaceSharpness {
  std::vector<double> sharpness;    // S(v); 0 for vertices without a usable face
  std::vector<Vec3> strand_normal;  // unit mean normal of the one-ring (zero if none)
  std::vector<uint32_t> ring_size;  // usable faces around v
  double mean = 0.0;                // mean of S over vertices that have a usable face
  size_t surface_vertices = 0;      // vertices with at least one usable face
  size_t degenerate_faces = 0;      // zero-area or non-finite faces, left out of every ring
  size_t cancelled_normals = 0;     // rings whose normals cancel; fell back to the largest face's
};

// Sharpness of `mesh` (world space, so P0 and the normals are those the strands use).
SurfaceSharpness computeSharpness(const TriangleMesh& mesh);

// Below this, S(v) is round-off on a flat ring (unit normals agree to ~1e-8), not a feature.
inline constexpr double kFlatSharpness = 1e-12;

}  // namespace glow
