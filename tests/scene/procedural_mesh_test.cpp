// Procedural meshes are closed, consistently oriented outward, and have the analytic volume.
#include "scene/procedural_mesh.h"

#include <gtest/gtest.h>

#include <map>

#include "core/error.h"

namespace glow {
namespace {

// Signed volume by the divergence theorem: sum over faces of x0 . (x1 x x2) / 6.
double signedVolume(const TriangleMesh& m) {
  double v = 0.0;
  for (const auto& t : m.triangles)
    v += glm::dot(m.positions[t[0]], glm::cross(m.positions[t[1]], m.positions[t[2]])) / 6.0;
  return v;
}

// Closed and consistently oriented: every directed edge appears once and its reverse once.
void expectClosedAndOriented(const TriangleMesh& m, const char* what) {
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (const auto& [e, count] : directed) {
    EXPECT_EQ(count, 1) << what << ": edge " << e.first << "-" << e.second << " used twice in one direction";
    EXPECT_EQ(directed.count({e.second, e.first}), 1u) << what << ": boundary edge " << e.first << "-" << e.second;
  }
}

TEST(ProceduralMesh, CubeIsClosedWithVolumeSizeCubed) {
  for (int64_t n : {0, 3}) {
    const TriangleMesh m = buildProceduralMesh(CubeMesh{.size = 2.0, .subdivisions = n});
    expectClosedAndOriented(m, "cube");
    EXPECT_NEAR(signedVolume(m), 8.0, 1e-12);
    EXPECT_EQ(m.positions.size(), size_t(6 * (n + 1) * (n + 1) + 2));  // Euler: V = F/2 + 2
  }
}

TEST(ProceduralMesh, ChamferedBoxHasBoxVolumeMinusEdgePrismsAndCorners) {
  const ChamferedBoxMesh box{.size = {2.0, 3.0, 4.0}, .chamfer = 0.2};
  const TriangleMesh m = buildProceduralMesh(box);
  expectClosedAndOriented(m, "chamfered box");
  // Cutting each edge removes a triangular prism of cross-section c^2/2 along the edge's length
  // between the cuts, and each corner a tetrahedron... counted as: V = abc - c^2 (a+b+c - 6c)... so
  // compute it directly: box minus 4 edges per axis of (c^2/2)(side - 2c) minus 8 corners of
  // volume (c^3)(1 - 1/6) (a c-cube minus the kept corner tetrahedron c^3/6).
  const double c = box.chamfer;
  const double sides = (box.size.x - 2 * c) + (box.size.y - 2 * c) + (box.size.z - 2 * c);
  const double expected = box.size.x * box.size.y * box.size.z - 4.0 * 0.5 * c * c * sides - 8.0 * (c * c * c - c * c * c / 6.0);
  EXPECT_NEAR(signedVolume(m), expected, 1e-12);
}

TEST(ProceduralMesh, GearStarTubeAndSphereAreClosedAndOutward) {
  const TriangleMesh gear = buildProceduralMesh(GearMesh{});
  const TriangleMesh star = buildProceduralMesh(StarPrismMesh{.points = 5, .outer_radius = 1, .inner_radius = 0.5, .height = 2});
  const TubeMesh tubeKind{.length = 2.0, .outer_radius = 0.2, .inner_radius = 0.1, .segments = 64};
  const TriangleMesh tube = buildProceduralMesh(tubeKind);
  const TriangleMesh sphere = buildProceduralMesh(SphereMesh{.radius = 1.0, .subdivisions = 3});
  expectClosedAndOriented(gear, "gear");
  expectClosedAndOriented(star, "star");
  expectClosedAndOriented(tube, "tube");
  expectClosedAndOriented(sphere, "sphere");
  EXPECT_GT(signedVolume(gear), 0.0);
  // Star: 2p triangles of the profile, each (1/2) R r sin(pi/p), times the height.
  EXPECT_NEAR(signedVolume(star), 2 * 5 * 0.5 * 1.0 * 0.5 * std::sin(kPi / 5) * 2.0, 1e-12);
  // Tube: annulus of two regular 64-gons times the length.
  const double polygon = 0.5 * 64 * std::sin(2 * kPi / 64);
  EXPECT_NEAR(signedVolume(tube), polygon * (0.04 - 0.01) * 2.0, 1e-12);
  EXPECT_NEAR(signedVolume(sphere), 4.0 / 3.0 * kPi, 0.05);
}

TEST(ProceduralMesh, ContradictoryParametersAreErrors) {
  EXPECT_THROW(buildProceduralMesh(GearMesh{.outer_radius = 1.0, .root_radius = 1.2}), GlowError);
  EXPECT_THROW(buildProceduralMesh(ChamferedBoxMesh{.size = {1, 1, 1}, .chamfer = 0.6}), GlowError);
  EXPECT_THROW(buildProceduralMesh(TubeMesh{.outer_radius = 0.1, .inner_radius = 0.2}), GlowError);
}

}  // namespace
}  // namespace glow
