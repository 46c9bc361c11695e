// glow wedge PRESET --vary POINTER=VALUES ... -o DIR: renders the preset at every point of a
// wedge (pipeline/wedge.h), one EXR per point, DIR/wedge.json and the contact sheet DIR/sheet.png;
// --shard I/N renders every N-th point from I, and glow wedge-merge DIR... puts the shards
// together. Thin: parse, plan, render each point through WedgeRenderer, write.
#include <tbb/global_control.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.h"
#include "common_options.h"
#include "io/atomic_file.h"
#include "pipeline/wedge_manifest.h"
#include "progress_bar.h"
#include "render/contact_sheet.h"

namespace glow::cli {

namespace fs = std::filesystem;

namespace {

struct WedgeOptions {
  std::string preset, out, shard;
  std::vector<std::string> vary;
  bool zip = false;
  RenderQualityOptions quality;
  PresetEditOptions edits;
  std::optional<int> threads;
};

void writeManifest(const std::string& dir, const Json& manifest, const Shard& shard) {
  writeFileAtomically((fs::path(dir) / wedgeManifestFileName(shard)).string(),
                      [&](std::ostream& out) { out << manifest.dump(2) << "\n"; });
}

// wedge.json and sheet.png of a whole wedge whose points are the files `sources`.
void writeSheet(const std::string& dir, const MergedWedge& wedge) {
  writeManifest(dir, wedge.manifest, Shard{0, 1});
  writePng((fs::path(dir) / "sheet.png").string(), composeContactSheet(wedgeContactSheet(wedge.manifest, wedge.sources)));
}

void run(const WedgeOptions& o, Report& report) {
  std::optional<tbb::global_control> threads;
  if (o.threads) threads.emplace(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(*o.threads));

  // The plan: every point's scene is made (and validated like a load) before anything renders.
  WedgePlan plan;
  plan.presetName = fs::path(o.preset).filename().string();
  plan.presetEdits = o.edits.assignments;
  plan.base = applyPresetEdits(readPresetFile(o.preset), o.edits.edits());
  plan.spp = o.quality.apply(plan.base);
  plan.seconds = o.quality.seconds;
  plan.combination = o.zip ? WedgeCombination::Zip : WedgeCombination::Product;
  const Json basePreset = presetToJson(plan.base);
  for (const std::string& v : o.vary) plan.axes.push_back(parseWedgeAxis(v, basePreset));
  const std::vector<WedgePoint> points = expandWedge(plan.axes, plan.combination);
  const Shard shard = o.shard.empty() ? Shard{} : parseShard(o.shard, "--shard");
  const std::vector<size_t> mine = shardPoints(points.size(), shard);
  std::vector<Scene> scenes;
  for (size_t p : mine) {
    Scene s = plan.base;
    for (const PresetEdit& e : points[p].edits)
      s = applyPresetEdit(s, e, "--vary " + e.text() + " (point " + std::to_string(p) + ")");
    scenes.push_back(std::move(s));
  }
  const Json planJson = wedgePlanJson(plan);
  const std::vector<std::string> labels = axisLabels(plan.axes);

  fs::create_directories(o.out);
  WedgeRenderer renderer;
  std::vector<Json> records;
  const bool terminal = isatty(STDERR_FILENO);
  size_t done = 0;
  for (size_t k : wedgeRenderOrder(scenes)) {
    const WedgePoint& point = points[mine[k]];
    const Scene& scene = scenes[k];
    ProgressBar progress("glow wedge: point " + std::to_string(point.index) + " (" + std::to_string(++done) + "/" +
                             std::to_string(mine.size()) + ")",
                         terminal);
    FinalRenderRequest request;
    request.spp = plan.spp;
    request.seconds = plan.seconds;
    request.progress = [&](const FinalRenderProgress& p) {
      if (report.showProgress()) progress.update(p);
    };
    const WedgePointRender r = renderer.render(scene, request);
    if (report.showProgress()) progress.finish();
    // The point's image as glow render makes it (the film may be shared with an earlier point).
    FinalRender image = r.render;
    if (scene.render.denoise) denoiseFinal(image, scene.render.denoiser);
    if (!image.denoiseError.empty()) throw GlowError("point " + std::to_string(point.index) + ": " + image.denoiseError);
    ExrOptions exr = finalRenderExrOptions(scene, image, false);
    exr.attributes.emplace_back("glow:wedge_point", std::to_string(point.index));
    exr.attributes.emplace_back("glow:wedge_label", pointLabel(point, labels));
    const std::string file = (fs::path(o.out) / wedgePointFileName(point.index)).string();
    writeExr(file, image.film, exr);
    report.wrote(file, "exr");
    records.push_back(wedgePointJson(point, labels, r));
    // After every point, so a shard that stops half-way says what it finished.
    if (shard.count > 1) writeManifest(o.out, wedgeManifestJson(planJson, shard, records), shard);
    char line[1024];
    std::snprintf(line, sizeof line, "point %zu (%s): %lld spp in %.2f s; strands %s, solve %s, BVH %s%s", point.index,
                  pointLabel(point, labels).c_str(), static_cast<long long>(r.render.spp), r.render.seconds,
                  r.reused.strands ? "reused" : "built", r.reused.glow ? "reused" : "solved",
                  r.reused.surfaces ? "reused" : "built", r.reused.film ? ", film reused" : "");
    report.summaryLine(line);
  }
  Json& summary = report.summary();
  summary["points"] = points.size();
  summary["rendered_points"] = mine.size();
  summary["shard"] = {shard.index, shard.count};
  summary["directory"] = o.out;
  if (shard.count > 1) {
    writeManifest(o.out, wedgeManifestJson(planJson, shard, records), shard);
    report.wrote((fs::path(o.out) / ("wedge-shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) +
                                     ".json")).string(), "json");
    report.summaryLine("wedge shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) + ": " +
                       std::to_string(mine.size()) + " of " + std::to_string(points.size()) + " points in " + o.out +
                       "; glow wedge-merge " + o.out + " builds wedge.json and sheet.png");
    return;
  }
  MergedWedge whole;
  whole.manifest = wedgeManifestJson(planJson, shard, records);
  for (const Json& p : whole.manifest["points"])
    whole.sources.push_back((fs::path(o.out) / p["file"].get<std::string>()).string());
  writeSheet(o.out, whole);
  report.wrote((fs::path(o.out) / "wedge.json").string(), "json");
  report.wrote((fs::path(o.out) / "sheet.png").string(), "png");
  report.summaryLine("wedge: " + std::to_string(points.size()) + " points in " + o.out + ": wedge.json, sheet.png");
}

void runMerge(const std::vector<std::string>& dirs, std::string out, Report& report) {
  if (out.empty()) out = dirs.front();
  MergedWedge merged = mergeWedgeManifests(dirs);
  fs::create_directories(out);
  // Copy points rendered elsewhere into `out`, so it is the same as one unsharded wedge.
  for (size_t i = 0; i < merged.sources.size(); ++i) {
    const fs::path target = fs::path(out) / merged.manifest["points"][i]["file"].get<std::string>();
    if (fs::exists(target) && fs::equivalent(target, merged.sources[i])) continue;
    copyFileAtomically(merged.sources[i], target.string());
    merged.sources[i] = target.string();
  }
  writeSheet(out, merged);
  report.wrote((fs::path(out) / "wedge.json").string(), "json");
  report.wrote((fs::path(out) / "sheet.png").string(), "png");
  report.summary()["points"] = merged.sources.size();
  report.summary()["directory"] = out;
  report.summaryLine("merged " + std::to_string(merged.sources.size()) + " points into " + out +
                     ": wedge.json and sheet.png");
}

}  // namespace

void addWedgeCommand(CLI::App& app) {
  auto o = std::make_shared<WedgeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "wedge",
      "Render a preset at every point of a wedge: --vary POINTER=VALUES per axis (a list 10,30,100; lin:A:B:N; "
      "log:A:B:N), the Cartesian product of the axes or --zip. Writes DIR/point-NNNN.exr (each with its whole "
      "preset), DIR/wedge.json and the contact sheet DIR/sheet.png. --shard I/N renders every N-th point from I; "
      "glow wedge-merge then builds wedge.json and the sheet.");
  cmd->add_option("preset", o->preset, "Preset file (.json)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--vary", o->vary,
                  "An axis: POINTER=VALUES, e.g. /discharge/alpha0=10,30,100, /discharge/solver/integrator=euler,rk4, "
                  "/discharge/alpha0=log:1:1000:7 or /camera/exposure_ev=lin:-2:2:5 (repeatable)")
      ->required()
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_flag("--zip", o->zip, "Pair the i-th values of every axis instead of taking their Cartesian product");
  addRenderQualityOptions(*cmd, o->quality);
  cmd->add_option("--shard", o->shard, "Render only shard I of N (0-based): points I, I+N, I+2N, ...");
  cmd->add_option("--threads", o->threads, "Worker threads (default: all cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("-o,--out", o->out, "Output directory")->required();
  addPresetEditOption(*cmd, o->edits);
  auto common = addCommonOptions(*cmd);
  cmd->callback([o, common] { runReported("wedge", *common, [&](Report& r) { run(*o, r); }); });

  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  CLI::App* merge = app.add_subcommand(
      "wedge-merge",
      "Put the shards of a wedge together: checks that every point is present (naming any missing one), copies "
      "points from other directories into the output and writes wedge.json and the contact sheet sheet.png.");
  merge->add_option("dirs", *dirs, "Directories the shards wrote (glow wedge --shard I/N -o DIR)")->required();
  merge->add_option("-o,--out", *out, "Output directory (default: the first DIR)");
  auto mergeCommon = addCommonOptions(*merge);
  merge->callback([dirs, out, mergeCommon] {
    runReported("wedge-merge", *mergeCommon, [&](Report& r) { runMerge(*dirs, *out, r); });
  });
}

}  // namespace glow::cli
