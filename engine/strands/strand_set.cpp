#include "strands/strand_set.h"

#include <tbb/parallel_for.h>

#include "core/memory_budget.h"
#include "strands/root_distribution.h"
#include "strands/strand_curve.h"

namespace glow {

namespace {
// A generated strand: its sampled root, the strand, and its copy into the scene's set, plus 16
// bytes for writing it out (`glow strands`' JSON measured 0.9 bytes a strand above the rest,
// scripts/measure-memory.sh; docs/preset.md "Files and limits").
constexpr uint64_t kBytesPerStrand = 2 * sizeof(Strand) + 2 * sizeof(uint32_t) + 16;
}  // namespace

std::vector<Strand> generateMeshStrands(const TriangleMesh& mesh, const SurfaceSharpness& sharpness,
                                        const StrandSettings& settings, int32_t meshIndex,
                                        std::vector<std::string>& messages) {
  const std::string who = "mesh " + std::to_string(meshIndex) + ": ";
  if (sharpness.degenerate_faces)
    messages.push_back(who + std::to_string(sharpness.degenerate_faces) + " zero-area faces left out of the sharpness");
  if (sharpness.cancelled_normals)
    messages.push_back(who + std::to_string(sharpness.cancelled_normals) +
                       " vertices whose face normals cancel use their largest face's normal");
  if (settings.count == 0) return {};
  const RootDistribution roots = buildRootDistribution(sharpness, settings.threshold);
  if (roots.empty()) {
    messages.push_back(who + "no vertex is sharp enough (all faces flat or threshold too high): no strands");
    return {};
  }
  requireMemory(bytesFor(static_cast<uint64_t>(settings.count), kBytesPerStrand),
                "$.meshes[" + std::to_string(meshIndex) + "].strands.count = " + std::to_string(settings.count) + " strands");
  const std::vector<uint32_t> picked = sampleRoots(roots, static_cast<size_t>(settings.count), settings.seed);
  std::vector<Strand> strands(picked.size());
  tbb::parallel_for(size_t(0), picked.size(), [&](size_t i) {
    const uint32_t v = picked[i];
    strands[i].curve = buildStrandCurve(mesh.positions[v], sharpness.strand_normal[v], settings, i);
    strands[i].mesh = meshIndex;
    strands[i].root = v;
  });
  return strands;
}

std::vector<StrandSource> strandSources(const Scene& scene, const SceneGeometry& geometry) {
  std::vector<StrandSource> out;
  for (size_t m = 0; m < scene.meshes.size() && m < geometry.meshes.size(); ++m)
    out.push_back({geometry.meshes[m], scene.meshes[m].transform, scene.meshes[m].strands});
  return out;
}

std::vector<CubicBezier> handDrawnCurves(const Scene& scene) {
  std::vector<CubicBezier> out;
  for (const ExplicitStrand& s : scene.strands) out.push_back(s.curve);
  return out;
}

StrandSet generateStrands(std::span<const StrandSource> meshes, std::span<const CubicBezier> handDrawn) {
  uint64_t total = handDrawn.size();
  for (const StrandSource& m : meshes) total += static_cast<uint64_t>(m.settings.count);
  requireMemory(bytesFor(total, kBytesPerStrand),
                "the scene's " + std::to_string(total) + " strands (the sum of $.meshes[*].strands.count)");
  StrandSet set;
  set.sharpness.resize(meshes.size());
  for (size_t m = 0; m < meshes.size(); ++m) {
    const StrandSource& mesh = meshes[m];
    if (mesh.settings.count == 0) continue;
    // Through transformed(), so a mirrored mesh keeps outward normals and grows outwards.
    const TriangleMesh world = transformed(*mesh.mesh, mesh.transform.matrix());
    auto sharpness = std::make_shared<const SurfaceSharpness>(computeSharpness(world));
    set.sharpness[m] = sharpness;
    auto strands = generateMeshStrands(world, *sharpness, mesh.settings, static_cast<int32_t>(m), set.messages);
    set.strands.insert(set.strands.end(), strands.begin(), strands.end());
  }
  for (size_t i = 0; i < handDrawn.size(); ++i) {
    Strand s;
    s.curve = handDrawn[i];
    s.explicit_index = static_cast<int32_t>(i);
    set.strands.push_back(s);
  }
  return set;
}

StrandSet generateSceneStrands(const Scene& scene, const SceneGeometry& geometry) {
  return generateStrands(strandSources(scene, geometry), handDrawnCurves(scene));
}

}  // namespace glow
