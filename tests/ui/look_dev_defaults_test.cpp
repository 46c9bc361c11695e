// Look-dev defaults (document/look_dev_defaults.h): a new scene is framed and lit, a new mesh out
// of view is framed, an unlit scene gets the studio, strands start at the mesh's scale.
#include "document/look_dev_defaults.h"

#include <gtest/gtest.h>

#include "io/preset.h"
#include "render/renderer.h"

namespace glow::ui {
namespace {

const std::string kTemplate = std::string(GLOW_RESOURCE_DIR) + "/new_scene.json";

TEST(LookDevDefaults, ANewSceneIsFramedAndLitByTheStudio) {
  const Scene scene = newScene(kTemplate);
  EXPECT_TRUE(scene.environment.studio);
  const SceneGeometry geometry = loadSceneGeometry(scene);
  EXPECT_TRUE(inView(scene.camera, double(scene.render.width) / scene.render.height, subjectBounds(scene, geometry)));
  // Not black on black: the subject at the centre of a small render is clearly lit, as is the
  // backdrop behind the floor's edge (the top row).
  Scene small = scene;
  small.render.width = 64;
  small.render.height = 36;
  const Renderer renderer(buildRenderScene(small, geometry), rendererOptions(small.render));
  Film film(64, 36);
  renderer.renderPass(film, 8);
  const Rgb centre = film.mean(32, 18), top = film.mean(32, 0);
  EXPECT_GT(luminance(centre), 0.05) << "the box is dark";
  EXPECT_GT(luminance(top), 0.05) << "the backdrop is dark";
}

TEST(LookDevDefaults, ANewMeshOutOfViewIsFramedAndOneInViewLeavesTheCamera) {
  Scene scene = readPresetFile(std::string(GLOW_RESOURCE_DIR) + "/default.json");
  const double aspect = double(scene.render.width) / scene.render.height;
  const ProceduralMesh cube = proceduralMeshOfKind("cube");
  const TriangleMesh geometry = buildProceduralMesh(cube);

  const AddedMesh inView1 = withAddedMesh(scene, newMesh("cube", cube, geometry), geometry);
  EXPECT_FALSE(inView1.framed);
  EXPECT_EQ(inView1.scene.camera, scene.camera);

  SceneMesh far = newMesh("far cube", cube, geometry);
  far.transform.translate = Vec3(40.0, 0.0, -30.0);
  const AddedMesh framed = withAddedMesh(scene, far, geometry);
  EXPECT_FALSE(inView(scene.camera, aspect, worldBounds(geometry, far.transform)));
  EXPECT_TRUE(framed.framed);
  EXPECT_TRUE(inView(framed.scene.camera, aspect, worldBounds(geometry, far.transform)));
  EXPECT_EQ(framed.scene.meshes.size(), scene.meshes.size() + 1);
}

TEST(LookDevDefaults, AnUnlitSceneGetsTheStudioAndAGlowingOneKeepsItsLook) {
  const ProceduralMesh box = proceduralMeshOfKind("chamfered_box");
  const TriangleMesh geometry = buildProceduralMesh(box);
  Scene empty;  // a black constant environment, nothing glows
  EXPECT_TRUE(sceneIsUnlit(empty));
  const AddedMesh lit = withAddedMesh(empty, newMesh("box", box, geometry), geometry);
  EXPECT_TRUE(lit.lit);
  EXPECT_TRUE(lit.scene.environment.studio);

  // The default scene is dark on purpose: its strands light it.
  const Scene glowing = readPresetFile(std::string(GLOW_RESOURCE_DIR) + "/default.json");
  EXPECT_FALSE(sceneIsUnlit(glowing));
  const AddedMesh kept = withAddedMesh(glowing, newMesh("box", box, geometry), geometry);
  EXPECT_FALSE(kept.lit);
  EXPECT_EQ(kept.scene.environment, glowing.environment);
}

TEST(LookDevDefaults, StrandLengthScalesWithTheMeshBoundingBox) {
  const TriangleMesh unit = buildProceduralMesh(ProceduralMesh{CubeMesh{1.0, 0}});
  const TriangleMesh big = buildProceduralMesh(ProceduralMesh{CubeMesh{25.0, 0}});
  const SceneMesh a = newMesh("a", ProceduralMesh{CubeMesh{1.0, 0}}, unit);
  const SceneMesh b = newMesh("b", ProceduralMesh{CubeMesh{25.0, 0}}, big);
  EXPECT_NEAR(a.strands.length, kStrandLengthFraction * std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(b.strands.length / a.strands.length, 25.0, 1e-9);
  EXPECT_GT(a.strands.count, 0);
}

TEST(LookDevDefaults, ProceduralKindsByName) {
  EXPECT_TRUE(std::holds_alternative<GearMesh>(proceduralMeshOfKind("gear")));
  try {
    proceduralMeshOfKind("teapot");
    FAIL();
  } catch (const GlowError& e) {
    EXPECT_NE(std::string(e.what()).find("cube, chamfered_box, gear"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace glow::ui
