// Sharpness S(v) (supplement Eq. 3) against hand-computed values and on degenerate input.
#include "strands/sharpness.h"

#include <gtest/gtest.h>

#include "scene/procedural_mesh.h"

namespace glow {
namespace {

// A vertex at the origin whose ring is two faces facing +z and two facing +x.
TEST(Sharpness, MatchesHandComputedVarianceOfRingNormals) {
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 1, -1}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 5}, {0, 5, 4}};
  // Normals: +z, +z, then the x=0 plane: (0,1,0)x(0,1,-1) -> -x; both -x.
  // x-coordinates {0, 0, -1, -1}: variance 1/4; z-coordinates {1, 1, 0, 0}: 1/4; y: 0.
  const SurfaceSharpness s = computeSharpness(m);
  EXPECT_NEAR(s.sharpness[0], 0.5, 1e-15);
  // Mean normal of the ring (MODEL.md section 1, step 4): (-x + z) / sqrt(2).
  EXPECT_NEAR(s.strand_normal[0].x, -std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(s.strand_normal[0].z, std::sqrt(0.5), 1e-15);
}

TEST(Sharpness, FlatRingsAreExactlyZeroAndSharpnessIsRotationInvariant) {
  TriangleMesh cube = buildProceduralMesh(CubeMesh{.size = 1.0, .subdivisions = 3});
  const SurfaceSharpness a = computeSharpness(cube);
  // Sum of coordinate variances = trace of the normals' covariance: invariant under rotation.
  const Mat4 r = glm::rotate(Mat4(1.0), 0.7, glm::normalize(Vec3(1, 2, 3)));
  const SurfaceSharpness b = computeSharpness(transformed(cube, r));
  for (size_t v = 0; v < cube.positions.size(); ++v) {
    const Vec3& p = cube.positions[v];
    const int onBoundary = (std::abs(p.x) == 0.5) + (std::abs(p.y) == 0.5) + (std::abs(p.z) == 0.5);
    if (onBoundary == 1) EXPECT_EQ(a.sharpness[v], 0.0) << "face-interior vertex " << v;
    else EXPECT_GT(a.sharpness[v], 0.1) << "edge or corner vertex " << v;
    EXPECT_NEAR(a.sharpness[v], b.sharpness[v], 1e-9);
  }
}

TEST(Sharpness, DegenerateInputIsFiniteAndReported) {
  TriangleMesh m;
  // 0-2: a good triangle; 3: isolated vertex; 4-6 collinear (zero area); 7: duplicate-index face.
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}, {0, 0, 1}, {1, 0, 1}, {2, 0, 1}};
  m.triangles = {{0, 1, 2}, {4, 5, 6}, {0, 0, 1}};
  const SurfaceSharpness s = computeSharpness(m);
  EXPECT_EQ(s.degenerate_faces, 2u);
  EXPECT_EQ(s.ring_size[3], 0u);
  EXPECT_EQ(s.surface_vertices, 3u);
  for (size_t v = 0; v < m.positions.size(); ++v) {
    EXPECT_TRUE(std::isfinite(s.sharpness[v]));
    EXPECT_TRUE(isFinite(s.strand_normal[v]));
  }
}

TEST(Sharpness, NonManifoldFanWithCancellingNormalsFallsBackToLargestFace) {
  // Two back-to-back copies of one triangle (a non-manifold "double sheet"): at each of its
  // vertices the ring normals +z and -z cancel exactly, so there is no mean normal.
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {3, 3, 0}, {4, 3, 0}, {3, 4, 0}};
  m.triangles = {{3, 4, 5}, {3, 5, 4}};
  const SurfaceSharpness s = computeSharpness(m);
  EXPECT_EQ(s.cancelled_normals, 3u);
  EXPECT_NEAR(glm::length(s.strand_normal[3]), 1.0, 1e-12);
  EXPECT_NEAR(s.sharpness[3], 1.0, 1e-12);  // z-coordinates {1, -1}: variance 1
}

}  // namespace
}  // namespace glow
