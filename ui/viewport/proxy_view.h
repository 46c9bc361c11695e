#pragma once
// The drag proxy (Blender's solid mode while navigating): the scene rasterised with OpenGL in
// the frame the mouse moves, while the path tracer waits (viewport/drag_pacer.h): the meshes
// flat-shaded in their albedo, the strands as lines coloured by the power they emit along them,
// and the glow as additive Gaussian splats as wide as the strands' active regions. The camera
// and the mesh transforms come from the document as it is now; the geometry, strands and glow
// from the newest built stages, the strands of a mesh being moved carried along with it.
#include <cstdint>
#include <memory>
#include <vector>

#include "pipeline/stage_cache.h"

namespace glow::ui {

class ProxyView {
 public:
  ProxyView() = default;
  ~ProxyView();
  ProxyView(const ProxyView&) = delete;
  ProxyView& operator=(const ProxyView&) = delete;

  // Draws `scene` into a width x height texture and returns its OpenGL name (rows bottom-up).
  // Waits for OpenGL to finish, so lastDrawMs() is the whole cost of the frame.
  unsigned draw(const Scene& scene, const SceneStages& stages, int width, int height);
  // Compiles the shaders and uploads what changed in `stages`, so the first frame of a drag
  // does not pay for it.
  void prepare(const SceneStages& stages);
  double lastDrawMs() const { return lastDrawMs_; }  // wall clock
  double lastCpuMs() const { return lastCpuMs_; }    // CPU time of the process (all threads) in that draw

 private:
  struct MeshRange {
    int32_t baseVertex = 0;
    uint32_t firstIndex = 0, indexCount = 0;
  };
  struct StrandRange {
    int32_t mesh = -1;  // Strand::mesh of the strands in the range
    uint32_t firstVertex = 0, vertexCount = 0;
  };
  void ensurePrograms();
  void ensureTarget(int width, int height);
  void uploadMeshes(const SceneStages& stages);
  void uploadStrands(const SceneStages& stages);

  unsigned meshProgram_ = 0, lineProgram_ = 0, splatProgram_ = 0;
  unsigned framebuffer_ = 0, colour_ = 0, depth_ = 0;
  int width_ = 0, height_ = 0;
  unsigned meshVao_ = 0, meshVbo_ = 0, meshEbo_ = 0;
  unsigned strandVao_ = 0, strandVbo_ = 0;
  std::vector<MeshRange> meshes_;
  std::vector<double> meshExtent_;  // largest |p| of each mesh's object-space points
  std::vector<StrandRange> lineRanges_, splatRanges_;
  uint32_t lineVertices_ = 0;  // the strand buffer holds line pairs, then splat points
  // What is uploaded: the geometry and the glow it was made from.
  std::vector<std::shared_ptr<const TriangleMesh>> uploadedMeshes_;
  std::shared_ptr<const StrandSet> uploadedStrands_;
  std::shared_ptr<const GlowField> uploadedGlow_;
  Scene strandsScene_;  // the scene the uploaded strands were built for (their transforms)
  double lastDrawMs_ = 0.0, lastCpuMs_ = 0.0;
};

}  // namespace glow::ui
