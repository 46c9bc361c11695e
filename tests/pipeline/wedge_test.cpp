// Wedge plans (pipeline/wedge.h): axes from --vary, their product and zip, labels, shards, and
// the render order that lets points share stages.
#include "pipeline/wedge.h"

#include <gtest/gtest.h>

#include <set>

#include "pipeline/shard.h"
#include "pipeline/stage_cache.h"
#include "support/test_paths.h"

namespace glow {
namespace {

using test::kDefaultPreset;

Json defaultPreset() { return presetToJson(readPresetFile(kDefaultPreset)); }

TEST(WedgeAxis, ListsLinAndLog) {
  const Json preset = defaultPreset();
  const WedgeAxis list = parseWedgeAxis("/discharge/alpha0=10,30,100", preset);
  EXPECT_EQ(list.pointer, "/discharge/alpha0");
  EXPECT_EQ(list.values, (std::vector<Json>{10, 30, 100}));
  EXPECT_EQ(parseWedgeAxis("/discharge/solver/integrator=euler,rk4", preset).values,
            (std::vector<Json>{"euler", "rk4"}));
  // Commas inside a JSON array do not split.
  EXPECT_EQ(parseWedgeAxis("/camera/position=[0,1,2],[3,4,5]", preset).values,
            (std::vector<Json>{Json::array({0, 1, 2}), Json::array({3, 4, 5})}));
  const WedgeAxis lin = parseWedgeAxis("/camera/exposure_ev=lin:-2:2:5", preset);
  EXPECT_EQ(lin.values, (std::vector<Json>{-2.0, -1.0, 0.0, 1.0, 2.0}));
  const WedgeAxis log = parseWedgeAxis("/discharge/solver/tolerance=log:1e-3:1e3:7", preset);
  ASSERT_EQ(log.values.size(), 7u);
  for (int i = 0; i < 7; ++i) EXPECT_DOUBLE_EQ(log.values[i].get<double>(), std::pow(10.0, i - 3)) << i;
  EXPECT_EQ(log.values.front().get<double>(), 1e-3);  // the ends exactly as written
  EXPECT_EQ(log.values.back().get<double>(), 1e3);
  // An integer key gets integers.
  EXPECT_EQ(parseWedgeAxis("/render/max_depth=lin:1:7:4", preset).values, (std::vector<Json>{1, 3, 5, 7}));
  EXPECT_EQ(parseWedgeAxis("/discharge/alpha0=lin:5:5:1", preset).values, (std::vector<Json>{5.0}));
}

TEST(WedgeAxis, BadSpecsSayWhatIsWrong) {
  const Json preset = defaultPreset();
  auto message = [&](const std::string& vary) {
    try {
      parseWedgeAxis(vary, preset);
    } catch (const GlowError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("/discharge/alpha0").find("POINTER=VALUES"), std::string::npos);
  EXPECT_NE(message("discharge/alpha0=3").find("not a JSON pointer"), std::string::npos);
  EXPECT_NE(message("/discharge/alpha0=log:0:10:3").find("A > 0 and B > 0"), std::string::npos);
  EXPECT_NE(message("/discharge/alpha0=lin:1:10").find("lin:A:B:N"), std::string::npos);
  EXPECT_NE(message("/discharge/alpha0=lin:1:10:2.5").find("whole number"), std::string::npos);
  EXPECT_NE(message("/discharge/alpha0=lin:a:10:3").find("\"a\" is not a finite number"), std::string::npos);
  EXPECT_NE(message("/render/max_depth=lin:1:2:5").find("repeat"), std::string::npos);
  EXPECT_NE(message("/camera/position=[0,1").find("invalid JSON"), std::string::npos);
}

TEST(WedgeExpansion, ProductHasEveryCombinationWithTheLastAxisFastest) {
  const Json preset = defaultPreset();
  const std::vector<WedgeAxis> axes = {parseWedgeAxis("/discharge/alpha0=10,30,100", preset),
                                       parseWedgeAxis("/discharge/solver/integrator=euler,rk4", preset)};
  const std::vector<WedgePoint> points = expandWedge(axes, WedgeCombination::Product);
  ASSERT_EQ(points.size(), 6u);
  std::set<std::pair<double, std::string>> seen;
  for (size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(points[i].index, i);
    ASSERT_EQ(points[i].edits.size(), 2u);
    EXPECT_EQ(points[i].coordinates, (std::vector<size_t>{i / 2, i % 2}));
    EXPECT_EQ(points[i].edits[0].pointer, "/discharge/alpha0");
    EXPECT_EQ(points[i].edits[0].value, axes[0].values[i / 2]);
    EXPECT_EQ(points[i].edits[1].value, axes[1].values[i % 2]);
    seen.insert({points[i].edits[0].value.get<double>(), points[i].edits[1].value.get<std::string>()});
  }
  EXPECT_EQ(seen.size(), 6u);
}

TEST(WedgeExpansion, ZipPairsTheIthValues) {
  const Json preset = defaultPreset();
  const std::vector<WedgeAxis> axes = {parseWedgeAxis("/discharge/alpha0=10,30,100", preset),
                                       parseWedgeAxis("/camera/exposure_ev=-1,0,1", preset)};
  const std::vector<WedgePoint> points = expandWedge(axes, WedgeCombination::Zip);
  ASSERT_EQ(points.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(points[i].edits[0].value, axes[0].values[i]);
    EXPECT_EQ(points[i].edits[1].value, axes[1].values[i]);
    EXPECT_EQ(points[i].coordinates, (std::vector<size_t>{i, i}));
  }
  const std::vector<WedgeAxis> uneven = {axes[0], parseWedgeAxis("/camera/exposure_ev=-1,1", preset)};
  EXPECT_THROW(expandWedge(uneven, WedgeCombination::Zip), GlowError);
  EXPECT_THROW(expandWedge({axes[0], axes[0]}, WedgeCombination::Product), GlowError);
  EXPECT_THROW(expandWedge({}, WedgeCombination::Product), GlowError);
}

TEST(WedgeLabels, ShortestUniqueKeysAndReadableValues) {
  const Json preset = defaultPreset();
  const std::vector<WedgeAxis> axes = {parseWedgeAxis("/discharge/alpha0=10,30", preset),
                                       parseWedgeAxis("/meshes/1/strands/count=10,20", preset),
                                       parseWedgeAxis("/meshes/2/strands/count=5", preset),
                                       parseWedgeAxis("/discharge/solver/integrator=rk4", preset)};
  EXPECT_EQ(axisLabels(axes), (std::vector<std::string>{"alpha0", "1/strands/count", "2/strands/count", "integrator"}));
  const std::vector<WedgePoint> points = expandWedge(axes, WedgeCombination::Product);
  EXPECT_EQ(pointLabel(points[3], axisLabels(axes)),
            "alpha0=30  1/strands/count=20  2/strands/count=5  integrator=rk4");
  EXPECT_EQ(formatWedgeValue(Json(0.1 + 0.2)), "0.3");
  EXPECT_EQ(formatWedgeValue(Json(1e-3)), "0.001");
  EXPECT_EQ(formatWedgeValue(Json(12)), "12");
  EXPECT_EQ(wedgePointFileName(7), "point-0007.exr");
}

TEST(WedgeShards, EveryPointInExactlyOneShard) {
  for (int n : {1, 2, 3, 4, 7, 20}) {
    std::vector<int> owner(17, -1);
    for (int i = 0; i < n; ++i)
      for (size_t p : shardPoints(17, Shard{i, n})) {
        EXPECT_EQ(owner[p], -1) << "point " << p << " in two shards";
        EXPECT_EQ(p % n, static_cast<size_t>(i));  // every N-th from I
        owner[p] = i;
      }
    for (size_t p = 0; p < owner.size(); ++p) EXPECT_GE(owner[p], 0) << "point " << p << " in no shard of " << n;
  }
  EXPECT_EQ(parseShard("2/4", "--shard"), (Shard{2, 4}));
  EXPECT_THROW(parseShard("4/4", "--shard"), GlowError);
  EXPECT_THROW(parseShard("-1/4", "--shard"), GlowError);
  EXPECT_THROW(parseShard("1of4", "--shard"), GlowError);
}

TEST(WedgeShards, TilesAreBandsThatCoverTheFrameOnce) {
  for (int n : {1, 2, 3, 4, 7}) {
    int next = 0;
    for (int i = 0; i < n; ++i) {
      const PixelBounds b = tileBounds(50, 23, Shard{i, n});
      EXPECT_EQ(b.x0, 0);
      EXPECT_EQ(b.x1, 50);
      EXPECT_EQ(b.y0, next);
      EXPECT_GT(b.y1, b.y0);
      next = b.y1;
    }
    EXPECT_EQ(next, 23);
  }
  EXPECT_THROW(tileBounds(50, 3, Shard{0, 4}), GlowError);
  EXPECT_EQ(parsePixelBounds("1,2,30,20", 50, 23, "--region"), (PixelBounds{1, 2, 30, 20}));
  EXPECT_THROW(parsePixelBounds("1,2,60,20", 50, 23, "--region"), GlowError);
  EXPECT_THROW(parsePixelBounds("5,2,5,20", 50, 23, "--region"), GlowError);
  EXPECT_THROW(parsePixelBounds("1,2,30", 50, 23, "--region"), GlowError);
}

// Camera outermost, discharge innermost: the order puts every camera of one alpha0 together
// (one solve each) and each strand setting's points together (one strand build each).
TEST(WedgeOrder, PointsSharingStagesRunTogether) {
  const Scene base = readPresetFile(kDefaultPreset);
  const Json preset = presetToJson(base);
  const std::vector<WedgeAxis> axes = {parseWedgeAxis("/camera/fov_deg=30,40,50", preset),
                                       parseWedgeAxis("/discharge/alpha0=10,30", preset),
                                       parseWedgeAxis("/meshes/1/strands/count=50,60", preset)};
  const std::vector<WedgePoint> points = expandWedge(axes, WedgeCombination::Product);
  std::vector<Scene> scenes;
  for (const WedgePoint& p : points) scenes.push_back(applyPresetEdits(base, p.edits));
  const std::vector<size_t> order = wedgeRenderOrder(scenes);
  ASSERT_EQ(order.size(), points.size());
  EXPECT_EQ(std::set<size_t>(order.begin(), order.end()).size(), points.size());
  int strandChanges = 0, solveChanges = 0;
  for (size_t k = 1; k < order.size(); ++k) {
    const Scene &a = scenes[order[k - 1]], &b = scenes[order[k]];
    const bool sameStrands = strandStageKey(a) == strandStageKey(b);
    strandChanges += !sameStrands;
    solveChanges += !(sameStrands && dischargeStageKey(a) == dischargeStageKey(b));
  }
  EXPECT_EQ(strandChanges, 1);  // 2 strand settings
  EXPECT_EQ(solveChanges, 3);   // 2 x 2 solves
}

}  // namespace
}  // namespace glow
