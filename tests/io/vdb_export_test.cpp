// `glow export-vdb` (io/vdb_export.h): the volume read back with OpenVDB has the renderer's
// glow in it. Along a few rays, the line integral of the "emission" grid (trilinear, fine steps)
// matches the radiance the path tracer gives the same ray (MODEL.md section 4's line integral)
// within trilinear interpolation's bound, and converges to it as the voxels shrink; a ray past
// the glow finds nothing in either; the grid is narrow-band and its density is the emission's
// luminance.
#include <gtest/gtest.h>

#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>

#include "io/vdb_export.h"
#include "render/glow_scenes.h"
#include "render/path_tracer.h"
#include "support/glow_queries.h"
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

// The path tracer's radiance along one ray (no surfaces, black sky: the glow alone): the mean
// and its standard error from the samples' spread.
struct Estimate {
  Rgb mean{0.0}, standardError{0.0};
};
Estimate renderedRadiance(const RenderScene& scene, const Ray& ray, int samples) {
  Rgb sum(0.0), sumSq(0.0);
  for (int i = 0; i < samples; ++i) {
    Sampler sampler(SamplerKind::Independent, 0x9e3779b97f4a7c15ull, static_cast<uint32_t>(i));
    const Rgb l = tracePath(scene, ray, sampler, IntegratorSettings{}).radiance;
    sum += l;
    sumSq += l * l;
  }
  Estimate e;
  e.mean = sum / double(samples);
  for (int c = 0; c < 3; ++c)
    e.standardError[c] = std::sqrt(std::max(0.0, sumSq[c] / samples - e.mean[c] * e.mean[c]) / (samples - 1.0));
  return e;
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

openvdb::Vec3SGrid::Ptr readEmission(const std::string& path) {
  openvdb::initialize();
  openvdb::io::File file(path);
  file.open();
  auto grid = openvdb::gridPtrCast<openvdb::Vec3SGrid>(file.readGrid(kVdbEmissionGrid));
  file.close();
  return grid;
}

// Trilinear interpolation (OpenVDB's BoxSampler, Cycles' default) of the cross-section
// exp(-r^2 / w^2) sampled every h is lowest, relative to the truth, where the ray passes half a
// voxel from the sample points along both axes across it: 1 - exp(-2 (h/2)^2 / w^2). 11.8% at
// the default h = w0/2, 0.78% at w0/8; second order in h.
double interpolationBound(double h, double w) { return 1.0 - std::exp(-2.0 * (0.5 * h) * (0.5 * h) / (w * w)); }

TEST(VdbExport, LineIntegralsOfTheGridMatchTheRenderer) {
  const auto g = curvedStrandScene();
  const double w0 = 0.05;
  test::TempDir dir;
  const VdbExportResult written = writeGlowVdb(dir.file("glow.vdb"), *g.field, {});
  EXPECT_DOUBLE_EQ(written.voxelSize, 0.5 * w0) << "half the root width";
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
  const double radius = w0 * std::sqrt(std::log(1e3));
  const double tubeVoxels = kPi * radius * radius * 1.2 / std::pow(written.voxelSize, 3);
  EXPECT_LT(double(written.activeVoxels), 2.0 * tubeVoxels);
  EXPECT_GT(double(written.activeVoxels), 0.5 * tubeVoxels);
  const openvdb::CoordBBox box = emission->evalActiveVoxelBoundingBox();
  EXPECT_LT(double(written.activeVoxels), 0.5 * double(box.volume()));

  // Each voxel holds the emission at its centre as OpenVDB's transform places it (what Blender
  // and Houdini use), and density is its Rec.709 luminance.
  // The truth is the whole field's emission from the tests' own strand search
  // (support/glow_queries.h), independent of the export's lists of strands per leaf.
  auto colour = emission->getConstAccessor();
  const test::GlowQueries queries(*g.field);
  size_t checked = 0;
  for (auto it = density->cbeginValueOn(); it; ++it) {
    const openvdb::Vec3f e = colour.getValue(it.getCoord());
    ASSERT_NEAR(*it, 0.2126f * e.x() + 0.7152f * e.y() + 0.0722f * e.z(), 1e-6f * (1.0f + *it));
    if (checked++ % 97 != 0) continue;
    const openvdb::Vec3d x = emission->indexToWorld(it.getCoord());
    const Vec3 truth = queries.emission(Vec3(x.x(), x.y(), x.z()));
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(e[c], truth[c], 1e-6 * (1.0 + truth[c])) << "voxel " << it.getCoord();
  }

  // Along rays through the glow, the grid's line integral matches the path tracer's radiance
  // within the interpolation bound (and 4 standard errors of the render): at the default voxel
  // size, and four times finer, where the bound is 15 times smaller.
  VdbExportOptions fine;
  fine.voxelSize = written.voxelSize / 4.0;
  writeGlowVdb(dir.file("fine.vdb"), *g.field, fine);
  const auto fineEmission = readEmission(dir.file("fine.vdb"));
  const Ray rays[] = {
      {Vec3(0.0, 0.19, 2.0), Vec3(0.0, 0.0, -1.0)},                    // through the middle
      {Vec3(-0.3, 0.12, 2.0), Vec3(0.0, 0.0, -1.0)},                   // off the axis
      {Vec3(0.3, 2.0, 0.3), glm::normalize(Vec3(0.05, -1.0, -0.15))},  // obliquely, from above
      {Vec3(-2.0, 0.05, 0.02), glm::normalize(Vec3(1.0, 0.02, 0.0))},  // along the strand's chord
  };
  for (const Ray& ray : rays) {
    const Estimate rendered = renderedRadiance(*g.render, ray, 16384);
    ASSERT_GT(rendered.mean.x, 0.0) << "the ray must cross the glow";
    for (const auto& [grid, h] : {std::pair{emission, written.voxelSize}, std::pair{fineEmission, fine.voxelSize}}) {
      const Rgb integral = gridLineIntegral(*grid, ray, 4.0, h / 8.0);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(integral[c], rendered.mean[c],
                    interpolationBound(h, w0) * rendered.mean[c] + 4.0 * rendered.standardError[c] + 1e-9)
            << "voxel " << h << ", channel " << c << " of the ray from (" << ray.origin.x << ", " << ray.origin.y
            << ", " << ray.origin.z << ")";
    }
  }
  const Ray past{Vec3(0.0, 1.0, 2.0), Vec3(0.0, 0.0, -1.0)};
  EXPECT_EQ(renderedRadiance(*g.render, past, 64).mean, Rgb(0.0));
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
  options.voxelSize = 1e-5;  // ~1e12 voxels: refused before anything is allocated
  try {
    chooseVoxelSize(*g.field, options);
    ADD_FAILURE() << "a voxel size of 1e-5 was accepted";
  } catch (const GlowError& e) {
    EXPECT_NE(std::string(e.what()).find("choose a larger --voxel"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace glow
