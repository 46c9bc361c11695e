#include "strands/sharpness.h"

namespace glow {

namespace {

// A face is usable when its normal is defined: finite, non-zero area relative to its edges.
bool unitFaceNormal(const TriangleMesh& mesh, size_t face, Vec3& normal, double& area2) {
  const Vec3 n = faceAreaNormal(mesh, face);
  area2 = glm::length(n);
  if (!std::isfinite(area2) || area2 <= 0.0) return false;
  // Relative test: a sliver whose area vanishes against its edge lengths has no stable normal.
  const auto& t = mesh.triangles[face];
  const double edge2 = glm::length(mesh.positions[t[1]] - mesh.positions[t[0]]) *
                       glm::length(mesh.positions[t[2]] - mesh.positions[t[0]]);
  if (area2 <= 1e-14 * edge2) return false;
  normal = n / area2;
  return true;
}

}  // namespace

SurfaceSharpness computeSharpness(const TriangleMesh& mesh) {
  const size_t nv = mesh.positions.size(), nf = mesh.triangles.size();
  SurfaceSharpness out;
  out.sharpness.assign(nv, 0.0);
  out.strand_normal.assign(nv, Vec3(0.0));
  out.ring_size.assign(nv, 0);

  std::vector<Vec3> faceNormal(nf, Vec3(0.0));
  std::vector<char> usable(nf, 0);
  std::vector<double> largestArea(nv, 0.0);
  std::vector<Vec3> largestNormal(nv, Vec3(0.0));
  std::vector<Vec3> normalSum(nv, Vec3(0.0));

  // Pass 1: unit face normals and their per-vertex sums (the mean of the ring).
  for (size_t f = 0; f < nf; ++f) {
    double area2 = 0.0;
    if (!unitFaceNormal(mesh, f, faceNormal[f], area2)) {
      ++out.degenerate_faces;
      continue;
    }
    usable[f] = 1;
    for (uint32_t v : mesh.triangles[f]) {
      normalSum[v] += faceNormal[f];
      ++out.ring_size[v];
      if (area2 > largestArea[v]) {
        largestArea[v] = area2;
        largestNormal[v] = faceNormal[f];
      }
    }
  }
  // Pass 2: population variance about the ring mean; two passes so a flat ring gives 0, not
  // the cancellation error of E[n^2] - E[n]^2.
  std::vector<Vec3> ringMean(nv, Vec3(0.0));
  for (size_t v = 0; v < nv; ++v)
    if (out.ring_size[v]) ringMean[v] = normalSum[v] / static_cast<double>(out.ring_size[v]);
  for (size_t f = 0; f < nf; ++f) {
    if (!usable[f]) continue;
    for (uint32_t v : mesh.triangles[f]) {
      const Vec3 d = faceNormal[f] - ringMean[v];
      out.sharpness[v] += glm::dot(d, d);
    }
  }
  double total = 0.0;
  for (size_t v = 0; v < nv; ++v) {
    if (!out.ring_size[v]) continue;
    ++out.surface_vertices;
    out.sharpness[v] /= static_cast<double>(out.ring_size[v]);
    if (out.sharpness[v] < kFlatSharpness) out.sharpness[v] = 0.0;
    total += out.sharpness[v];
    // The strand leaves along the mean normal of the adjacent faces (MODEL.md section 1, step 4).
    const double len = glm::length(normalSum[v]);
    if (len > 1e-9 * out.ring_size[v]) {
      out.strand_normal[v] = normalSum[v] / len;
    } else {
      out.strand_normal[v] = largestNormal[v];  // a fan whose normals cancel (non-manifold)
      ++out.cancelled_normals;
    }
  }
  out.mean = out.surface_vertices ? total / static_cast<double>(out.surface_vertices) : 0.0;
  return out;
}

}  // namespace glow
