// Strand generation cost (issue "Foundation": fandisk under 5 ms, 1M faces under 1 s on one core):
// sharpness + root sampling + Bezier curves, the work a strand slider tick re-runs.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <filesystem>

#include "io/mesh_file.h"
#include "scene/procedural_mesh.h"
#include "strands/strand_set.h"

namespace glow {
namespace {

void generate(benchmark::State& state, const TriangleMesh& mesh, int64_t count) {
  tbb::global_control oneCore(tbb::global_control::max_allowed_parallelism, 1);
  const StrandSettings settings{.count = count, .length_jitter = 0.2, .control_jitter = 0.1, .end_jitter = 0.1, .seed = 1};
  for (auto _ : state) {
    std::vector<std::string> messages;
    const SurfaceSharpness s = computeSharpness(mesh);
    auto strands = generateMeshStrands(mesh, s, settings, 0, messages);
    benchmark::DoNotOptimize(strands.data());
  }
  state.counters["faces"] = static_cast<double>(mesh.triangles.size());
  state.counters["strands"] = static_cast<double>(count);
}

void BM_StrandsFandisk(benchmark::State& state) {
  const std::string path = std::string(GLOW_SHARED_MESH_DIR) + "/fandisk.obj";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("../shared/meshes/fandisk.obj not found");
    return;
  }
  static const TriangleMesh mesh = loadMeshFile(path);
  generate(state, mesh, 2000);
}
BENCHMARK(BM_StrandsFandisk)->Unit(benchmark::kMillisecond);

void BM_StrandsMillionFaces(benchmark::State& state) {
  // 6 faces x 289^2 quads x 2 triangles = 1,002,252 triangles.
  static const TriangleMesh mesh = buildProceduralMesh(CubeMesh{.size = 1.0, .subdivisions = 288});
  generate(state, mesh, 10000);
}
BENCHMARK(BM_StrandsMillionFaces)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace glow

BENCHMARK_MAIN();
