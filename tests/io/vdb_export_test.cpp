// `glow export-vdb` (io/vdb_export.h): the volume read back with OpenVDB has the renderer's
// glow in it. Along a few rays, the line integral of the "emission" grid (trilinear, fine steps)
// matches the radiance the path tracer gives the same ray (MODEL.md section 4's line integral),
// and a ray past the glow finds nothing in either; the grid is narrow-band and its density is
// the emission's luminance.
#include <gtest/gtest.h>

#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>

#include "io/vdb_export.h"
#include "render/glow_scenes.h"
#include "render/path_tracer.h"
#include "support/test_paths.h"

namespace glow {
namespace {

testing::GlowTestScene curvedStrandScene() {
  Scene scene;
  scene.discharge = testing::constantStrandSettings(0.05);
  scene.strands.push_back(
      ExplicitStrand{CubicBezier{{Vec3(-0.5, 0.0, 0.0), Vec3(-0.2, 0.25, 0.05), Vec3(0.2, 0.25, -0.05), Vec3(0.5, 0.0, 0.0)}}});
  return testing::buildGlowScene(scene);
}

// The path tracer's mean radiance along one ray (no surfaces, black sky: the glow alone).
Rgb renderedRadiance(const RenderScene& scene, const Ray& ray, int samples) {
  Rgb sum(0.0);
  for (int i = 0; i < samples; ++i) {
    Sampler sampler(SamplerKind::Independent, 0x9e3779b97f4a7c15ull, static_cast<uint32_t>(i));
    sum += tracePath(scene, ray, sampler, IntegratorSettings{}).radiance;
  }
  return sum / double(samples);
}

Rgb gridLineIntegral(const openvdb::Vec3SGrid& grid, const Ray& ray, double length, double step) {
  const openvdb::tools::GridSampler<openvdb::Vec3SGrid, openvdb::tools::BoxSampler> sampler(grid);
  Rgb sum(0.0);
  for (double t = 0.5 * step; t < length; t += step) {
    const Vec3 x = ray.at(t);
    const openvdb::Vec3f e = sampler.wsSample(openvdb::Vec3d(x.x, x.y, x.z));
    sum += Rgb(e.x(), e.y(), e.z()) * step;
  }
  return sum;
}

TEST(VdbExport, LineIntegralsOfTheGridMatchTheRenderer) {
  const auto g = curvedStrandScene();
  test::TempDir dir;
  const VdbExportResult written = writeGlowVdb(dir.file("glow.vdb"), *g.field, {});
  EXPECT_DOUBLE_EQ(written.voxelSize, 0.025) << "half the root width 0.05";
  EXPECT_GT(written.activeVoxels, 1000u);

  openvdb::initialize();
  openvdb::io::File file(dir.file("glow.vdb"));
  file.open();
  const auto emission = openvdb::gridPtrCast<openvdb::Vec3SGrid>(file.readGrid(kVdbEmissionGrid));
  const auto density = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid(kVdbDensityGrid));
  file.close();
  ASSERT_TRUE(emission && density) << "grids \"emission\" (Vec3f) and \"density\" (float)";
  EXPECT_EQ(emission->activeVoxelCount(), written.activeVoxels);
  EXPECT_EQ(density->activeVoxelCount(), written.activeVoxels);
  EXPECT_DOUBLE_EQ(emission->voxelSize().x(), written.voxelSize);

  // Narrow-band: the active voxels fill about the active regions' volume (R = w sqrt(ln 1/tau)
  // around a curve of length ~1.2), far fewer than the bounding box holds.
  const double radius = 0.05 * std::sqrt(std::log(1e3));
  const double tubeVoxels = kPi * radius * radius * 1.2 / std::pow(written.voxelSize, 3);
  EXPECT_LT(double(written.activeVoxels), 2.0 * tubeVoxels);
  EXPECT_GT(double(written.activeVoxels), 0.5 * tubeVoxels);
  const openvdb::CoordBBox box = emission->evalActiveVoxelBoundingBox();
  EXPECT_LT(double(written.activeVoxels), 0.5 * double(box.volume()));

  // Density is the emission's Rec.709 luminance, voxel by voxel.
  auto colour = emission->getConstAccessor();
  for (auto it = density->cbeginValueOn(); it; ++it) {
    const openvdb::Vec3f e = colour.getValue(it.getCoord());
    ASSERT_NEAR(*it, 0.2126f * e.x() + 0.7152f * e.y() + 0.0722f * e.z(), 1e-6f * (1.0f + *it));
  }

  const Ray rays[] = {
      {Vec3(0.0, 0.19, 2.0), Vec3(0.0, 0.0, -1.0)},                          // through the middle
      {Vec3(-0.3, 0.12, 2.0), Vec3(0.0, 0.0, -1.0)},                         // off the axis
      {Vec3(0.3, 2.0, 0.3), glm::normalize(Vec3(0.05, -1.0, -0.15))},        // obliquely, from above
      {Vec3(-2.0, 0.05, 0.02), glm::normalize(Vec3(1.0, 0.02, 0.0))},         // along the strand's chord
  };
  for (const Ray& ray : rays) {
    const Rgb rendered = renderedRadiance(*g.render, ray, 4096);
    const Rgb grid = gridLineIntegral(*emission, ray, 4.0, written.voxelSize / 8.0);
    ASSERT_GT(rendered.x, 0.0) << "the ray must cross the glow";
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(grid[c], rendered[c], 0.04 * rendered[c] + 1e-9)
          << "channel " << c << " of the ray from (" << ray.origin.x << ", " << ray.origin.y << ", " << ray.origin.z
          << ")";
  }
  const Ray past{Vec3(0.0, 1.0, 2.0), Vec3(0.0, 0.0, -1.0)};
  EXPECT_EQ(renderedRadiance(*g.render, past, 64), Rgb(0.0));
  EXPECT_EQ(gridLineIntegral(*emission, past, 4.0, written.voxelSize / 8.0), Rgb(0.0));
}

TEST(VdbExport, VoxelSizeFollowsTheWidthsAndTheBudget) {
  const auto g = curvedStrandScene();
  VdbExportOptions options;
  EXPECT_DOUBLE_EQ(chooseVoxelSize(*g.field, options).voxelSize, 0.025);
  options.maxActiveVoxels = 1000;
  const VdbExportResult coarse = chooseVoxelSize(*g.field, options);
  EXPECT_TRUE(coarse.coarsened);
  EXPECT_LE(coarse.estimatedVoxels, 1000.0);
  EXPECT_GT(coarse.voxelSize, 0.025);
  options.voxelSize = 0.01;  // asked for: kept, whatever the budget
  EXPECT_DOUBLE_EQ(chooseVoxelSize(*g.field, options).voxelSize, 0.01);
  EXPECT_THROW(chooseVoxelSize(GlowField{}, {}), GlowError);
}

}  // namespace
}  // namespace glow
