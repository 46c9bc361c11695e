// glow export-vdb PRESET -o glow.vdb [--voxel SIZE]: the solved glow as an OpenVDB volume
// (io/vdb_export.h) for Blender's Volume object and Houdini.
#include <memory>

#include "commands.h"
#include "common_options.h"
#include "number_options.h"
#include "io/atomic_file.h"
#include "io/preset.h"
#include "io/vdb_export.h"
#include "pipeline/scene_glow.h"

namespace glow::cli {

namespace {

struct ExportVdbOptions {
  std::string preset, out;
  double voxel = 0.0;
};

void run(const ExportVdbOptions& o, Report& report) {
  checkOutputWritable(o.out, {".vdb"});  // before solving (io/atomic_file.h)
  const LoadedScene loaded = loadScene(o.preset);
  std::vector<std::string> messages;
  const GlowField field = forScene(o.preset, [&] { return makeGlowField(loaded.scene, loaded.geometry, &messages); });
  for (const std::string& m : messages) report.note(m);
  VdbExportOptions options;
  options.voxelSize = o.voxel;
  const VdbExportResult r = writeGlowVdb(o.out, field, options);
  report.wrote(o.out, "vdb");
  if (r.coarsened)
    report.note("voxel size enlarged to " + std::to_string(r.voxelSize) + " to keep the grid under " +
                std::to_string(static_cast<long long>(options.maxActiveVoxels)) + " voxels (--voxel sets it)");
  report.detail("estimated " + std::to_string(static_cast<long long>(r.estimatedVoxels)) + " active voxels");
  report.summaryLine("wrote " + o.out + ": " + std::to_string(r.activeVoxels) + " active voxels of " +
                     std::to_string(r.voxelSize) + " world units, grids \"emission\" (RGB) and \"density\"");
  Json& s = report.summary();
  s["voxel_size"] = r.voxelSize;
  s["active_voxels"] = r.activeVoxels;
  s["strands"] = field.strandCount();
  s["solver"] = solverFlagsJson(field.diagnostics());
}

}  // namespace

void addExportVdbCommand(CLI::App& app) {
  auto o = std::make_shared<ExportVdbOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export-vdb",
      "Write the preset's solved glow as an OpenVDB volume: an RGB \"emission\" grid (the renderer's emission "
      "density) and a float \"density\" grid (its luminance), narrow-band around the active regions.");
  cmd->add_option("preset", o->preset, "Preset (.json)")->required();
  cmd->add_option("-o,--out", o->out, "Output .vdb")->required();
  cmd->add_option("--voxel", o->voxel,
                  "Voxel size in world units (default: half the narrowest root width w0, coarsened to stay under 4e7 "
                  "active voxels)")
      ->check(numberIn(0.0, 1e6, true));
  auto common = addCommonOptions(*cmd);
  cmd->callback([o, common] { runReported("export-vdb", *common, [&](Report& r) { run(*o, r); }); });
}

}  // namespace glow::cli
