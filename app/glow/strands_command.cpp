// glow strands MESH_OR_PRESET: sharpness, root sampling and Bezier strands (MODEL.md section 1).
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.h"
#include "common/cli_values.h"
#include "common_options.h"
#include "core/interrupt.h"
#include "io/atomic_file.h"
#include "io/file_access.h"
#include "io/mesh_file.h"
#include "number_options.h"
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
  PresetEditOptions edits;
};

// A mesh file becomes a one-mesh scene with 200 strands unless --count says otherwise.
LoadedScene sceneFromInput(const std::string& input, const std::vector<PresetEdit>& edits) {
  const std::string ext = std::filesystem::path(input).extension().string();
  if (ext == ".json") return loadScene(input, edits);
  LoadedScene loaded;
  SceneMesh mesh;
  mesh.name = std::filesystem::path(input).stem().string();
  mesh.source = MeshFile{absolutePath(input)};
  mesh.strands.count = 200;
  loaded.scene.meshes.push_back(mesh);
  loaded.scene = applyPresetEdits(loaded.scene, edits);
  const auto* file = loaded.scene.meshes.size() == 1 ? std::get_if<MeshFile>(&loaded.scene.meshes[0].source) : nullptr;
  if (file && MeshSource(*file) == mesh.source)
    // Errors name the file the user gave, without a preset's JSON path.
    loaded.geometry.meshes.push_back(std::make_shared<TriangleMesh>(loadMeshFile(input)));
  else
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

// The output's format: --format, else the name's extension (.json, .obj, .ply); when both name
// one they agree (issue 14: no file of one format under another's name).
StrandFormat chosenFormat(const StrandsOptions& o) {
  if (o.format.empty())
    return *parseStrandFormat(outputFormat(o.out, {".json", ".obj", ".ply"}, "-o (without --format)").substr(1));
  const StrandFormat asked = *parseStrandFormat(o.format);
  const std::string ext = lowerExtension(o.out);
  const std::optional<StrandFormat> byName = ext.empty() ? std::nullopt : parseStrandFormat(ext.substr(1));
  if (byName && *byName != asked) failPath(o.out, "the name says " + ext.substr(1) + " but --format says " + o.format);
  return asked;
}

void run(const StrandsOptions& o, Report& report) {
  // The outputs first (io/atomic_file.h's output rules).
  resolveOutputPath(o.out);
  const StrandFormat format = chosenFormat(o);
  checkOutputWritable(o.out);
  if (!o.heatmap.empty()) checkOutputWritable(o.heatmap, {".ply"}, "--heatmap");
  LoadedScene loaded = sceneFromInput(o.input, o.edits.edits());
  // Meshes without strands in the preset (a floor, a glass tube) stay without.
  for (SceneMesh& m : loaded.scene.meshes)
    if (m.strands.count > 0) applyOverrides(o, m.strands);
  const Scene& scene = loaded.scene;

  StrandSet set;
  std::vector<TriangleMesh> worlds;
  std::vector<SurfaceSharpness> sharpness;
  std::vector<std::vector<uint32_t>> roots(scene.meshes.size());
  worlds.reserve(scene.meshes.size());
  forScene(o.input, [&] {
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
      throwIfInterrupted();
      worlds.push_back(transformed(*loaded.geometry.meshes[m], scene.meshes[m].transform.matrix()));
      for (const auto& w : loaded.geometry.meshes[m]->warnings) set.messages.push_back(w);
      sharpness.push_back(computeSharpness(worlds.back()));
      auto strands = generateMeshStrands(worlds.back(), sharpness.back(), scene.meshes[m].strands,
                                         static_cast<int32_t>(m), set.messages);
      for (const Strand& s : strands) roots[m].push_back(s.root);
      set.strands.insert(set.strands.end(), strands.begin(), strands.end());
    }
    const StrandSet handDrawn = generateStrands({}, handDrawnCurves(scene));
    set.strands.insert(set.strands.end(), handDrawn.strands.begin(), handDrawn.strands.end());
  });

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
      ->transform(countIn(0, 1e7));
  cmd->add_option("--threshold", o->threshold, "Sharpness threshold lambda: keep S >= lambda * mean(S)")
      ->check(numberIn(0.0, 1000.0));
  cmd->add_option("--length", o->length, "Strand length L in world units")->check(numberIn(1e-9, 1e6));
  cmd->add_option("--jitter", o->jitter, "Control- and end-point jitter, relative to L")->check(numberIn(0.0, 10.0));
  cmd->add_option("--seed", o->seed, "Random seed")->check(app::seedValidator());
  cmd->add_option("-o,--out", o->out, "Output strands file (.json, .obj or .ply)")->required();
  cmd->add_option("--format", o->format,
                  "json (exact Bezier control points), obj (polylines, grouped by mesh) or ply (polylines with "
                  "per-point strand, mesh, root and u attributes); default: from --out's extension")
      ->check(CLI::IsMember({"json", "obj", "ply"}));
  cmd->add_option("--segments", o->segments, "Polyline segments per strand for obj and ply (default 16)")
      ->transform(countIn(1, 1024));
  cmd->add_option("--heatmap", o->heatmap, "Also write the mesh coloured by sharpness (.ply), roots in white");
  addPresetEditOption(*cmd, o->edits);
  auto common = addCommonOptions(*cmd);
  cmd->callback([o, common] { runReported("strands", *common, [&](Report& r) { run(*o, r); }); });
}

}  // namespace glow::cli
