// The editor's document without a window: every edit gets a revision, undo and redo bring back
// the revision of the state they restore, a gesture that ends where it began is no edit, and the
// dirty flag is the revision against the one saved.
#include "document/scene_document.h"

#include <gtest/gtest.h>

namespace glow {
namespace {

Scene sceneWithExposure(double ev) {
  Scene s;
  s.camera.exposure_ev = ev;
  return s;
}

TEST(SceneDocument, EveryEditHasANewRevisionAndUndoRestoresTheOld) {
  SceneDocument doc(sceneWithExposure(0.0), "a.json");
  const uint64_t r0 = doc.revision();
  EXPECT_FALSE(doc.dirty());
  doc.apply(sceneWithExposure(1.0));
  const uint64_t r1 = doc.revision();
  EXPECT_NE(r1, r0);
  EXPECT_TRUE(doc.dirty());
  doc.apply(sceneWithExposure(2.0));
  EXPECT_NE(doc.revision(), r1);
  doc.undo();
  EXPECT_EQ(doc.revision(), r1);
  EXPECT_EQ(doc.scene().camera.exposure_ev, 1.0);
  doc.undo();
  EXPECT_EQ(doc.revision(), r0);
  EXPECT_FALSE(doc.dirty()) << "back at the saved state";
  EXPECT_FALSE(doc.canUndo());
  doc.redo();
  EXPECT_EQ(doc.revision(), r1);
  EXPECT_TRUE(doc.dirty());
}

TEST(SceneDocument, AGestureIsOneUndoStepAndOneThatEndsWhereItBeganIsNone) {
  SceneDocument doc(sceneWithExposure(0.0), "");
  const uint64_t r0 = doc.revision();
  for (double ev : {0.5, 1.0, 1.5}) doc.edit(sceneWithExposure(ev));  // a slider drag
  EXPECT_TRUE(doc.editing());
  doc.commitEdit();
  EXPECT_TRUE(doc.canUndo());
  doc.undo();
  EXPECT_EQ(doc.scene().camera.exposure_ev, 0.0);
  EXPECT_FALSE(doc.canUndo()) << "the whole drag was one step";

  // Dragged away and back: no undo step, and the revision the renderer already has.
  doc.edit(sceneWithExposure(3.0));
  EXPECT_NE(doc.revision(), r0);
  doc.edit(sceneWithExposure(0.0));
  doc.commitEdit();
  EXPECT_EQ(doc.revision(), r0);
  EXPECT_FALSE(doc.canUndo());
}

TEST(SceneDocument, ANewEditClearsRedoAndSavingCleansTheDocument) {
  SceneDocument doc(sceneWithExposure(0.0), "");
  doc.apply(sceneWithExposure(1.0));
  doc.undo();
  EXPECT_TRUE(doc.canRedo());
  doc.apply(sceneWithExposure(5.0));
  EXPECT_FALSE(doc.canRedo());
  EXPECT_TRUE(doc.dirty());
  Scene saved = doc.scene();
  const uint64_t before = doc.revision();
  doc.markSaved(saved, "b.json");
  EXPECT_FALSE(doc.dirty());
  EXPECT_EQ(doc.revision(), before) << "saving the same scene is no edit";
  EXPECT_EQ(doc.path(), "b.json");
  // A save that rebased paths (a new base_dir) is a new state, and it is the saved one.
  saved.base_dir = "/elsewhere";
  doc.markSaved(saved, "/elsewhere/b.json");
  EXPECT_NE(doc.revision(), before);
  EXPECT_FALSE(doc.dirty());
}

TEST(SceneDocument, ANewSceneIsDirtyUntilSaved) {
  SceneDocument doc;
  doc.reset(sceneWithExposure(0.0), "", /*saved=*/false);
  EXPECT_TRUE(doc.dirty());
  doc.markSaved(doc.scene(), "c.json");
  EXPECT_FALSE(doc.dirty());
}

TEST(SceneDocument, RenamingIsAnEditOfTheDocument) {
  // The renderer re-renders nothing for a rename (StageCache.ARenameOrExposureRebuildsNothing),
  // but the document is still dirty and undoable.
  Scene s;
  s.meshes.push_back(SceneMesh{});
  SceneDocument doc(s, "d.json");
  s.meshes[0].name = "renamed";
  doc.apply(s);
  EXPECT_TRUE(doc.dirty());
  doc.undo();
  EXPECT_EQ(doc.scene().meshes[0].name, "");
}

}  // namespace
}  // namespace glow
