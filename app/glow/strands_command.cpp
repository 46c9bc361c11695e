// glow strands MESH_OR_PRESET: sharpness, root sampling and Bezier strands (MODEL.md section 1).
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.h"
#include "common_options.h"
#include "core/error.h"
#include "io/output_path.h"
#include "io/preset.h"
#include "io/strand_export.h"
#include "strands/root_distribution.h"
#include "strands/strand_set.h"

namespace glow::cli {

namespace {

struct StrandsOptions {
  std::string input, out, heatmap, format;
  int segments = 16;
  std::optional<int64_t> count;
  std::optional<double> threshold, length, jitter;
  std::optional<uint64_t> seed;
};

// A mesh file becomes a one-mesh scene with 200 strands unless --count says otherwise.
LoadedScene sceneFromInput(const std::string& input) {
  const std::string ext = std::filesystem::path(input).extension().string();
  if (ext == ".json") return loadScene(input);
  LoadedScene loaded;
  SceneMesh mesh;
  mesh.name = std::filesystem::path(input).stem().string();
  mesh.source = MeshFile{std::filesystem::absolute(input).string()};
  mesh.strands.count = 200;
  loaded.scene.meshes.push_back(mesh);
  loaded.geometry = loadSceneGeometry(loaded.scene);
  return loaded;
}

void applyOverrides(const StrandsOptions& o, StrandSettings& s) {
  if (o.count) s.count = *o.count;
  if (o.threshold) s.threshold = *o.threshold;
  if (o.length) s.length = *o.length;
  if (o.jitter) s.control_jitter = s.end_jitter = *o.jitter;
  if (o.seed) s.seed = *o.seed;
}

// The output's extension (.json, .obj, .ply) or --format; when both name a format they agree
// (issue 14: no file of one format under another's name).
StrandFormat chosenFormat(const StrandsOptions& o) {
  const std::string ext = lowerExtension(o.out);
  const std::optional<StrandFormat> byName = parseStrandFormat(ext.empty() ? ext : ext.substr(1));
  if (o.format.empty()) {
    if (!byName)
      throw GlowError("cannot write " + o.out + ": the name must end in .json, .obj or .ply, or --format must say "
                      "the format");
    return *byName;
  }
  const StrandFormat asked = *parseStrandFormat(o.format);
  if (byName && *byName != asked)
    throw GlowError("cannot write " + o.out + ": the name says " + ext.substr(1) + " but --format says " + o.format);
  return asked;
}

void run(const StrandsOptions& o, Report& report) {
  // The outputs first (io/output_path.h).
  const StrandFormat format = chosenFormat(o);
  requireOutputPath(o.out);
  if (!o.heatmap.empty()) requireOutputPath(o.heatmap, {".ply"});
  LoadedScene loaded = sceneFromInput(o.input);
  // Meshes without strands in the preset (a floor, a glass tube) stay without.
  for (SceneMesh& m : loaded.scene.meshes)
    if (m.strands.count > 0) applyOverrides(o, m.strands);
  const Scene& scene = loaded.scene;

  StrandSet set;
  std::vector<TriangleMesh> worlds;
  std::vector<SurfaceSharpness> sharpness;
  std::vector<std::vector<uint32_t>> roots(scene.meshes.size());
  worlds.reserve(scene.meshes.size());
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    worlds.push_back(transformed(*loaded.geometry.meshes[m], scene.meshes[m].transform.matrix()));
    for (const auto& w : loaded.geometry.meshes[m]->warnings) set.messages.push_back(w);
    sharpness.push_back(computeSharpness(worlds.back()));
    auto strands = generateMeshStrands(worlds.back(), sharpness.back(), scene.meshes[m].strands,
                                       static_cast<int32_t>(m), set.messages);
    for (const Strand& s : strands) roots[m].push_back(s.root);
    set.strands.insert(set.strands.end(), strands.begin(), strands.end());
  }
  for (const Strand& s : explicitStrands(scene)) set.strands.push_back(s);

  const char* formatName = format == StrandFormat::Obj ? "obj" : format == StrandFormat::Ply ? "ply" : "json";
  switch (format) {
    case StrandFormat::Json: writeStrandsJson(o.out, set); break;
    case StrandFormat::Obj: writeStrandsObj(o.out, set, o.segments); break;
    case StrandFormat::Ply: writeStrandsPly(o.out, set, o.segments); break;
  }
  report.wrote(o.out, formatName);
  for (const auto& msg : set.messages) report.note(msg);
  for (size_t m = 0; m < scene.meshes.size(); ++m)
    report.detail("mesh " + std::to_string(m) + " (" + scene.meshes[m].name + "): " + std::to_string(roots[m].size()) +
                  " strands");
  report.summaryLine("wrote " + std::to_string(set.strands.size()) + " strands to " + o.out + " (" + formatName + ")");
  if (!o.heatmap.empty()) {
    std::vector<SharpnessHeatmapPart> parts;
    for (size_t m = 0; m < worlds.size(); ++m) parts.push_back({&worlds[m], &sharpness[m]});
    writeSharpnessHeatmap(o.heatmap, parts, roots);
    report.wrote(o.heatmap, "ply");
    report.summaryLine("wrote sharpness heat map to " + o.heatmap);
  }
  report.summary()["strands"] = set.strands.size();
  report.summary()["format"] = formatName;
  report.summary()["messages"] = set.messages;
}

}  // namespace

void addStrandsCommand(CLI::App& app) {
  auto o = std::make_shared<StrandsOptions>();
  CLI::App* cmd = app.add_subcommand(
      "strands",
      "Generate glow strands from a mesh's sharp features (supplement section 2): per-vertex sharpness, "
      "roots sampled by sharpness, cubic Bezier strands along the mean normal. Options override the "
      "preset's strand settings on every mesh that has strands.");
  cmd->add_option("input", o->input, "Mesh (.obj .off .ply .stl .om) or preset (.json)")->required();
  cmd->add_option("--count", o->count, "Strands per mesh (default 200 for a mesh, else the preset's)")
      ->check(CLI::Range(int64_t(0), int64_t(10'000'000)));
  cmd->add_option("--threshold", o->threshold, "Sharpness threshold lambda: keep S >= lambda * mean(S)")
      ->check(CLI::Range(0.0, 1000.0));
  cmd->add_option("--length", o->length, "Strand length L in world units")->check(CLI::Range(1e-9, 1e6));
  cmd->add_option("--jitter", o->jitter, "Control- and end-point jitter, relative to L")->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--seed", o->seed, "Random seed");
  cmd->add_option("-o,--out", o->out, "Output strands file (.json, .obj or .ply)")->required();
  cmd->add_option("--format", o->format,
                  "json (exact Bezier control points), obj (polylines, grouped by mesh) or ply (polylines with "
                  "per-point strand, mesh, root and u attributes); default: from --out's extension")
      ->check(CLI::IsMember({"json", "obj", "ply"}));
  cmd->add_option("--segments", o->segments, "Polyline segments per strand for obj and ply (default 16)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--heatmap", o->heatmap, "Also write the mesh coloured by sharpness (.ply), roots in white");
  auto common = addCommonOptions(*cmd);
  cmd->callback([o, common] { runReported("strands", *common, [&](Report& r) { run(*o, r); }); });
}

}  // namespace glow::cli
