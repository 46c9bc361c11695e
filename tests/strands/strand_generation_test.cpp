// Root sampling and strand curves (MODEL.md section 1): where roots land, their distribution,
// the threshold's monotonicity, straight strands without jitter, determinism, degenerate meshes.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <map>
#include <set>

#include "io/mesh_file.h"
#include "io/preset.h"
#include "scene/procedural_mesh.h"
#include "strands/root_distribution.h"
#include "strands/strand_curve.h"
#include "strands/strand_set.h"
#include "support/chi_square.h"
#include "support/test_paths.h"

namespace glow {
namespace {

std::vector<Strand> strandsOn(const TriangleMesh& mesh, StrandSettings s, std::vector<std::string>* notes = nullptr) {
  std::vector<std::string> messages;
  auto strands = generateMeshStrands(mesh, computeSharpness(mesh), s, 0, messages);
  if (notes) *notes = messages;
  return strands;
}

int boundaryCoordinates(const Vec3& p, double half) {
  return (std::abs(p.x) == half) + (std::abs(p.y) == half) + (std::abs(p.z) == half);
}

TEST(StrandRoots, CubeRootsAreOnEdgesOrCorners) {
  for (int64_t subdivisions : {0, 1, 5}) {
    const TriangleMesh cube = buildProceduralMesh(CubeMesh{.size = 2.0, .subdivisions = subdivisions});
    const auto strands = strandsOn(cube, StrandSettings{.count = 2000, .seed = 11});
    ASSERT_EQ(strands.size(), 2000u);
    for (const Strand& s : strands)
      EXPECT_GE(boundaryCoordinates(cube.positions[s.root], 1.0), 2) << "root on a face interior, subdivisions "
                                                                     << subdivisions;
  }
}

// Vertices incident to an edge whose faces meet at a dihedral (normal deviation) >= 30 degrees,
// computed here from the geometry alone, independently of the sharpness code.
std::vector<char> sharpEdgeVertices(const TriangleMesh& m, double degrees) {
  std::map<std::pair<uint32_t, uint32_t>, std::vector<Vec3>> edgeNormals;
  for (size_t f = 0; f < m.triangles.size(); ++f) {
    const Vec3 n = glm::normalize(faceAreaNormal(m, f));
    for (int k = 0; k < 3; ++k) {
      auto e = std::minmax(m.triangles[f][k], m.triangles[f][(k + 1) % 3]);
      edgeNormals[{e.first, e.second}].push_back(n);
    }
  }
  std::vector<char> sharp(m.positions.size(), 0);
  const double cosLimit = std::cos(degrees * kPi / 180.0);
  for (const auto& [e, normals] : edgeNormals)
    if (normals.size() == 2 && glm::dot(normals[0], normals[1]) <= cosLimit) sharp[e.first] = sharp[e.second] = 1;
  return sharp;
}

TEST(StrandRoots, FandiskRootsAreNearlyAllOnSharpEdges) {
  const std::string path = test::sharedMesh("fandisk.obj");
  GLOW_REQUIRE_SHARED_MESH(path);
  const TriangleMesh mesh = loadMeshFile(path);
  const auto sharp = sharpEdgeVertices(mesh, 30.0);
  const auto strands = strandsOn(mesh, StrandSettings{.count = 2000, .threshold = 1.0, .seed = 1});
  ASSERT_EQ(strands.size(), 2000u);
  size_t onSharp = 0;
  for (const Strand& s : strands) onSharp += sharp[s.root];
  const double fraction = double(onSharp) / strands.size();
  // Uniform sampling of vertices would land on sharp-edge vertices this often: the test can fail.
  const double uniform = double(std::count(sharp.begin(), sharp.end(), 1)) / sharp.size();
  std::cout << "[ fandisk  ] roots on >=30 deg edges: " << 100 * fraction << "% (uniform sampling: "
            << 100 * uniform << "%)\n";
  EXPECT_GE(fraction, 0.97);
  EXPECT_LT(uniform, 0.5);
}

TEST(StrandRoots, EmpiricalDistributionMatchesNormalisedSharpness) {
  const TriangleMesh gear = buildProceduralMesh(GearMesh{.teeth = 8});
  const SurfaceSharpness s = computeSharpness(gear);
  const RootDistribution d = buildRootDistribution(s, 1.0);
  ASSERT_GT(d.candidates.size(), 10u);
  const size_t n = 200000;
  const auto roots = sampleRoots(d, n, 42);
  std::map<uint32_t, double> counts;
  for (uint32_t r : roots) counts[r] += 1.0;
  // Expected counts straight from S: S(v) / sum over the kept vertices (MODEL.md section 1, step 2).
  double keptTotal = 0.0;
  for (size_t v = 0; v < s.sharpness.size(); ++v)
    if (s.sharpness[v] > 0.0 && s.sharpness[v] >= s.mean) keptTotal += s.sharpness[v];
  std::vector<double> observed, expected;
  for (size_t v = 0; v < s.sharpness.size(); ++v) {
    const bool kept = s.sharpness[v] > 0.0 && s.sharpness[v] >= s.mean;
    if (!kept) {
      EXPECT_EQ(counts.count(v), 0u) << "masked vertex " << v << " was sampled";
      continue;
    }
    observed.push_back(counts[v]);
    expected.push_back(n * s.sharpness[v] / keptTotal);
  }
  const auto chi = testing::chiSquareTest(observed, expected);
  EXPECT_GT(chi.pValue, 1e-3) << chi.describe();
}

TEST(StrandRoots, RaisingThresholdNeverAddsCandidates) {
  const TriangleMesh star = buildProceduralMesh(StarPrismMesh{});
  const TriangleMesh box = buildProceduralMesh(ChamferedBoxMesh{});
  for (const TriangleMesh* mesh : {&star, &box}) {
    const SurfaceSharpness s = computeSharpness(*mesh);
    std::set<uint32_t> previous;
    for (double lambda = 0.0; lambda <= 8.0; lambda += 0.25) {
      const auto d = buildRootDistribution(s, lambda);
      const std::set<uint32_t> now(d.candidates.begin(), d.candidates.end());
      if (lambda > 0.0) {
        for (uint32_t v : now) EXPECT_TRUE(previous.count(v)) << "lambda " << lambda << " added vertex " << v;
      }
      previous = now;
    }
  }
}

TEST(StrandCurves, ZeroJitterGivesStraightStrandsAlongTheNormalFromTheRoot) {
  const TriangleMesh box = buildProceduralMesh(ChamferedBoxMesh{});
  const Transform t{.translate = {1, 2, 3}, .rotate_deg = {10, 20, 30}, .scale = {1.5, 1.5, 1.5}};
  const TriangleMesh world = transformed(box, t.matrix());
  const SurfaceSharpness s = computeSharpness(world);
  const auto strands = strandsOn(world, StrandSettings{.count = 300, .length = 0.4, .seed = 5});
  for (const Strand& st : strands) {
    const Vec3 root = transformPoint(t.matrix(), box.positions[st.root]);
    EXPECT_EQ(st.curve.p[0], root);  // exactly the world-space root vertex
    const Vec3 n = s.strand_normal[st.root];
    for (int k = 1; k < 4; ++k) {
      const Vec3 expected = root + (k * 0.4 / 3.0) * n;
      EXPECT_NEAR(glm::length(st.curve.p[k] - expected), 0.0, 1e-12);
    }
  }
}

TEST(StrandCurves, JitterMovesControlAndEndPointsWithinTheirAmplitude) {
  const StrandSettings s{.length = 1.0, .length_jitter = 0.5, .control_jitter = 0.1, .end_jitter = 0.2, .seed = 3};
  const Vec3 root(1, 1, 1), n(0, 0, 1);
  bool moved = false;
  for (uint64_t i = 0; i < 500; ++i) {
    const CubicBezier c = buildStrandCurve(root, n, s, i);
    EXPECT_EQ(c.p[0], root);
    // The length L' is in [0.5, 1.5]; offsets are bounded by jitter * L'.
    for (int k = 1; k < 3; ++k) {
      const double along = glm::dot(c.p[k] - root, n);
      EXPECT_LE(along, k / 3.0 * 1.5 + 0.1 * 1.5 + 1e-12);
    }
    const double off = glm::length(c.p[3] - root - n * glm::dot(c.p[3] - root, n));
    EXPECT_LE(off, 0.2 * 1.5 + 1e-12);
    moved |= off > 1e-3;
  }
  EXPECT_TRUE(moved);
}

TEST(StrandGeneration, SameSeedSameStrandsOnAnyThreadCount) {
  const TriangleMesh gear = buildProceduralMesh(GearMesh{});
  const StrandSettings s{.count = 5000, .length_jitter = 0.3, .control_jitter = 0.2, .end_jitter = 0.2, .seed = 9};
  std::vector<Strand> one, two;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = strandsOn(gear, s);
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = strandsOn(gear, s);
  }
  ASSERT_EQ(one.size(), two.size());
  for (size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].root, two[i].root);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(one[i].curve.p[k], two[i].curve.p[k]);
  }
  // A different seed gives different strands.
  StrandSettings other = s;
  other.seed = 10;
  EXPECT_NE(strandsOn(gear, other)[0].curve.p[3], one[0].curve.p[3]);
}

TEST(StrandGeneration, AllFlatMeshGivesNoStrandsAndSaysSo) {
  std::vector<std::string> notes;
  const auto strands = strandsOn(buildProceduralMesh(PlaneMesh{.subdivisions = 8}), StrandSettings{.count = 100}, &notes);
  EXPECT_TRUE(strands.empty());
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes.back().find("no vertex is sharp enough"), std::string::npos);
}

TEST(StrandGeneration, DegenerateMeshesGiveFiniteStrandsOrAMessage) {
  // Isolated vertex, zero-area face, an open boundary, and a non-manifold fan of three triangles
  // on one edge, all in one mesh.
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, -1, 0.5}, {9, 9, 9}, {2, 0, 0}, {3, 0, 0}};
  m.triangles = {{0, 1, 2}, {0, 1, 3}, {0, 1, 4}, {0, 6, 7}};
  std::vector<std::string> notes;
  const auto strands = strandsOn(m, StrandSettings{.count = 200, .control_jitter = 0.3, .seed = 1}, &notes);
  EXPECT_FALSE(strands.empty());
  for (const Strand& s : strands) {
    EXPECT_NE(s.root, 5u) << "isolated vertex used as a root";
    for (const Vec3& p : s.curve.p) EXPECT_TRUE(isFinite(p));
  }
  EXPECT_FALSE(notes.empty());  // the zero-area face is reported
}

TEST(StrandGeneration, SceneCombinesMeshesInWorldSpaceAndExplicitStrands) {
  Scene scene;
  SceneMesh box;
  box.source = ProceduralMesh{ChamferedBoxMesh{}};
  box.transform.translate = {10, 0, 0};
  box.strands.count = 50;
  scene.meshes = {box, SceneMesh{}};  // the second mesh has no strands
  scene.strands.push_back(ExplicitStrand{CubicBezier{{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0)}}});
  SceneGeometry geometry;
  for (const auto& m : scene.meshes)
    geometry.meshes.push_back(std::make_shared<TriangleMesh>(buildProceduralMesh(std::get<ProceduralMesh>(m.source))));
  const StrandSet set = generateSceneStrands(scene, geometry);
  ASSERT_EQ(set.strands.size(), 51u);
  for (size_t i = 0; i < 50; ++i) {
    EXPECT_EQ(set.strands[i].mesh, 0);
    EXPECT_EQ(set.strands[i].curve.p[0], geometry.meshes[0]->positions[set.strands[i].root] + Vec3(10, 0, 0));
  }
  EXPECT_EQ(set.strands[50].explicit_index, 0);
  EXPECT_EQ(set.strands[50].curve.p[3], Vec3(3, 0, 0));
}

}  // namespace
}  // namespace glow

namespace glow {
namespace {

// A mirroring transform (negative scale) flips a mesh's winding; the strands must still grow out
// of it, on each axis, and be the mirror images of the unmirrored mesh's strands (same roots by
// the same seed, no jitter so the curves are exact).
TEST(StrandGeneration, MirroredMeshesGrowStrandsOutwardsOnEveryAxis) {
  Scene scene;
  SceneMesh box;
  box.source = ProceduralMesh{ChamferedBoxMesh{}};
  box.strands = StrandSettings{.count = 150, .length = 0.3, .seed = 4};
  scene.meshes.push_back(box);
  const SceneGeometry geometry = loadSceneGeometry(scene);
  const StrandSet plain = generateSceneStrands(scene, geometry);
  ASSERT_EQ(plain.strands.size(), 150u);
  for (int axis = 0; axis < 3; ++axis) {
    Scene mirrored = scene;
    mirrored.meshes[0].transform.scale[axis] = -1.0;
    const StrandSet m = generateSceneStrands(mirrored, geometry);
    ASSERT_EQ(m.strands.size(), plain.strands.size()) << "axis " << axis;
    for (size_t i = 0; i < m.strands.size(); ++i) {
      const CubicBezier& c = m.strands[i].curve;
      // Outwards: the box is centred at the origin and convex, so a strand that grows out moves
      // away from the centre.
      ASSERT_GT(glm::dot(c.p[3] - c.p[0], c.p[0]), 0.0) << "axis " << axis << ", strand " << i << " grows inwards";
      for (int k = 0; k < 4; ++k) {
        Vec3 expected = plain.strands[i].curve.p[k];
        expected[axis] = -expected[axis];
        ASSERT_NEAR(glm::length(c.p[k] - expected), 0.0, 1e-9) << "axis " << axis << ", strand " << i << ", point " << k;
      }
    }
  }
}

}  // namespace
}  // namespace glow
