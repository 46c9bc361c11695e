// The Wedge panel's and the snapshot strip's actions without a window (panels.h): what the
// buttons, the K key, a click on a contact-sheet cell and the script all call. A wedge renders
// in the background into the sheet; adopting a cell and restoring a snapshot are each one undo
// step; the exported command line carries the unsaved changes.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "core/colormap.h"
#include "editor/editor_context.h"
#include "io/atomic_file.h"
#include "io/preset.h"
#include "panels/panels.h"
#include "support/test_paths.h"
#include "support/wedge_scene.h"

namespace glow::ui {
namespace {

void waitForWedge(const EditorContext& ctx) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (ctx.wedgeJob.running() && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_FALSE(ctx.wedgeJob.running()) << "the wedge did not finish in 5 minutes";
}

DisplayImage solid(int width, int height, unsigned char value) {
  return {width, height, std::vector<unsigned char>(static_cast<size_t>(width) * height * 3, value)};
}

// The mean of one channel over a cell of the sheet.
double cellMean(const WedgeSheet& sheet, size_t cell) {
  const auto& r = sheet.geometry.cellRects.at(cell);
  double sum = 0;
  size_t n = 0;
  for (int y = int(r[1]); y < int(r[3]); ++y)
    for (int x = int(r[0]); x < int(r[2]); ++x, ++n) sum += sheet.image.rgb[3 * (size_t(y) * sheet.image.width + x)];
  return sum / double(n);
}

TEST(WedgePanel, RendersInTheBackgroundThenACellIsAdoptedAsOneUndoStep) {
  EditorContext ctx;
  // The default scene: neon strands whose light the floor shows (the small test scene's is too dim).
  ctx.document.reset(readPresetFile(std::string(GLOW_RESOURCE_DIR) + "/default.json"), "");
  wedgeThis(ctx, WedgeAxisField::fromSpec("/discharge/alpha0", "30,300"));
  EXPECT_TRUE(ctx.wedge.open) << "Wedge this opens the panel";
  ASSERT_EQ(ctx.wedge.axes.size(), 1u);
  ctx.wedge.width = 64;
  ctx.wedge.height = 36;
  ctx.wedge.spp = 4;
  ASSERT_TRUE(startWedge(ctx)) << (ctx.errors.empty() ? "" : ctx.errors.back());
  EXPECT_TRUE(ctx.wedge.sheetOpen);
  ASSERT_TRUE(ctx.wedgeJob.latest()) << "the empty sheet is there at once";
  waitForWedge(ctx);
  const auto sheet = ctx.wedgeJob.latest();
  EXPECT_EQ(sheet->error, "");
  EXPECT_FALSE(sheet->running);
  ASSERT_EQ(sheet->points.size(), 2u);
  EXPECT_EQ(sheet->finished, 2u);
  EXPECT_EQ(sheet->done, std::vector<bool>({true, true}));
  // Ten times alpha0 grows the strands' light: the second cell is brighter (red channel).
  EXPECT_GT(cellMean(*sheet, 1), cellMean(*sheet, 0) + 1.0);

  const Json before = presetToJson(ctx.document.scene());
  ASSERT_TRUE(adoptWedgeCell(ctx, 1));
  EXPECT_EQ(ctx.document.scene().discharge.alpha0, 300.0);
  const auto changes = presetDifferences(before, presetToJson(ctx.document.scene()));
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].pointer, "/discharge/alpha0");
  EXPECT_EQ(changes[0].value, Json(300.0));
  ctx.document.undo();
  EXPECT_EQ(presetToJson(ctx.document.scene()), before);
  EXPECT_FALSE(ctx.document.canUndo()) << "adopting was exactly one step";

  EXPECT_FALSE(adoptWedgeCell(ctx, 2));
  EXPECT_NE(ctx.errors.back().find("no point 2"), std::string::npos) << ctx.errors.back();
}

TEST(WedgePanel, ABadValueIsRefusedBeforeAnythingRendersAndTheSheetStays) {
  EditorContext ctx;
  ctx.document.reset(test::smallGlowPresetScene(), "");
  EXPECT_FALSE(adoptWedgeCell(ctx, 0)) << "no sheet yet";
  wedgeThis(ctx, WedgeAxisField::fromSpec("/discharge/alpha0", "10,-5"));
  EXPECT_FALSE(startWedge(ctx));
  ASSERT_FALSE(ctx.errors.empty());
  // The load's error: the JSON path and the allowed range.
  EXPECT_NE(ctx.errors.back().find("/discharge/alpha0"), std::string::npos) << ctx.errors.back();
  EXPECT_NE(ctx.errors.back().find("[0, "), std::string::npos) << ctx.errors.back();
  EXPECT_FALSE(ctx.wedgeJob.running());
  EXPECT_EQ(ctx.wedgeJob.latest(), nullptr);
  // "Wedge this" on the same field replaces its axis rather than adding a second one.
  wedgeThis(ctx, WedgeAxisField::fromSpec("/discharge/alpha0", "log:10:1000:3"));
  EXPECT_EQ(ctx.wedge.axes.size(), 1u);
  EXPECT_EQ(ctx.wedge.axes[0].mode, WedgeAxisField::Mode::Log);
}

TEST(WedgePanel, TheCommandLineNamesThePresetFileAndCarriesTheUnsavedChanges) {
  test::TempDir dir;
  const std::string preset = dir.file("my scene.json");
  EditorContext ctx;
  ctx.document.reset(test::smallGlowPresetScene(), "");
  wedgeThis(ctx, WedgeAxisField::fromSpec("/discharge/solver/integrator", "euler,rk4"));
  ctx.wedge.width = 16;
  ctx.wedge.height = 9;
  ctx.wedge.spp = 1;
  ASSERT_TRUE(startWedge(ctx));
  waitForWedge(ctx);
  EXPECT_FALSE(exportWedgeCommand(ctx, "")) << "a never-saved scene has no file to name";
  EXPECT_NE(ctx.errors.back().find("save"), std::string::npos) << ctx.errors.back();

  ctx.document.markSaved(savePreset(ctx.document.scene(), preset), preset);
  Scene edited = ctx.document.scene();
  edited.render.seed = 77;
  edited.meshes[1].name = "the box";
  ctx.document.apply(edited);
  wedgeThis(ctx, WedgeAxisField::fromSpec("/discharge/alpha0", "lin:10:50:3"));
  ctx.wedge.bySeconds = true;
  ctx.wedge.seconds = 0.25;
  ASSERT_TRUE(startWedge(ctx));
  waitForWedge(ctx);
  ASSERT_TRUE(exportWedgeCommand(ctx, dir.file("wedge.sh")));
  EXPECT_EQ(ctx.wedge.command,
            "glow wedge '" + preset + "' --set '/meshes/1/name=the box' --set /render/seed=77"
            " --vary /discharge/solver/integrator=euler,rk4 --vary /discharge/alpha0=lin:10:50:3"
            " --resolution 16x9 --time 0.25 -o 'my scene-wedge'");
  const std::string script = readTextFile(dir.file("wedge.sh"));
  EXPECT_NE(script.find("\n" + ctx.wedge.command + "\n"), std::string::npos) << script;
}

TEST(Snapshots, TakeLabelCompareRemoveAndRestoreAsOneUndoStep) {
  EditorContext ctx;
  ctx.document.reset(test::smallGlowPresetScene(), "");
  takeSnapshot(ctx);
  EXPECT_TRUE(ctx.snapshots.empty()) << "no image shown yet: nothing to keep";
  EXPECT_FALSE(ctx.errors.empty());

  ctx.shownImage = solid(4, 2, 10);
  ctx.shownSamples = 8;
  takeSnapshot(ctx);
  Scene edited = ctx.document.scene();
  edited.discharge.alpha0 = 300;
  ctx.document.apply(edited);
  ctx.shownImage = solid(4, 2, 200);
  takeSnapshot(ctx);
  ASSERT_EQ(ctx.snapshots.list().size(), 2u);
  EXPECT_EQ(ctx.snapshots.list()[0].label, "#1");
  EXPECT_EQ(ctx.snapshots.list()[1].label, "#2  alpha0=300") << "the label names what changed";
  EXPECT_EQ(ctx.snapshots.list()[0].samplesPerPixel, 8);

  // A split at 0.5 of 4 columns: two of A, two of B; the difference of 190/255 through viridis.
  SnapshotCompare& c = ctx.snapshots.compare;
  c = {SnapshotCompare::Mode::Split, 0, 1, 0.5, 1.0};
  const DisplayImage split = ctx.snapshots.compareImage(ctx.shownImage);
  for (int x = 0; x < 4; ++x) EXPECT_EQ(split.rgb[3 * x], x < 2 ? 10 : 200) << x;
  c.mode = SnapshotCompare::Mode::Difference;
  const DisplayImage diff = ctx.snapshots.compareImage(ctx.shownImage);
  const Vec3 expected = viridis(190.0 / 255.0);
  EXPECT_NEAR(diff.rgb[0], 255 * expected.x, 0.5);
  EXPECT_NEAR(diff.rgb[1], 255 * expected.y, 0.5);
  EXPECT_NEAR(diff.rgb[2], 255 * expected.z, 0.5);
  // B the live image: a preview pass (half the size here) is compared at A's size; a live image
  // of another aspect ratio is another frame, and says so.
  c.b = -1;
  const DisplayImage preview = ctx.snapshots.compareImage(solid(2, 1, 10));  // A is solid 10 too
  EXPECT_EQ(preview.width, 4);
  EXPECT_EQ(preview.height, 2);
  const Vec3 none = viridis(0.0);
  for (size_t i = 0; i < preview.rgb.size(); i += 3) EXPECT_NEAR(preview.rgb[i], 255 * none.x, 0.5) << "no difference";
  EXPECT_THROW(ctx.snapshots.compareImage(solid(8, 2, 0)), GlowError);

  // Restoring #1's preset is one undo step; undo gives alpha0 300 back.
  restoreSnapshot(ctx, 0);
  EXPECT_EQ(ctx.document.scene().discharge.alpha0, 100.0);
  ctx.document.undo();
  EXPECT_EQ(ctx.document.scene().discharge.alpha0, 300.0);
  ctx.document.undo();
  EXPECT_FALSE(ctx.document.canUndo());

  // Removing A makes A the live image; B's index follows the list.
  c = {SnapshotCompare::Mode::Split, 0, 1, 0.5, 1.0};
  ctx.snapshots.remove(0);
  EXPECT_EQ(c.a, -1);
  EXPECT_EQ(c.b, 0);
  EXPECT_EQ(ctx.snapshots.sideLabel(c.b), "#2  alpha0=300");
}

}  // namespace
}  // namespace glow::ui
