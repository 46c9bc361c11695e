#include "script/script_runner.h"

#include <GLFW/glfw3.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>

#include "io/atomic_file.h"
#include "io/file_access.h"
#include "io/preset.h"
#include "document/look_dev_defaults.h"
#include "io/preset_edit.h"
#include "panels/panels.h"

namespace glow::ui {

namespace {

constexpr double kWaitTimeoutSeconds = 600.0;

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t i = std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5));
  return v[i];
}

}  // namespace

ScriptRunner ScriptRunner::load(const std::string& path) {
  ScriptRunner r;
  r.file_ = path;
  r.commands_ = parseScript(readRegularFile(path, kMaxScriptBytes, "script"), path);
  return r;
}

void ScriptRunner::fail(const Command& c, const std::string& why) {
  std::cerr << "glow-editor: script " << file_ << ":" << c.line << ": " << why << "\n";
  exitCode_ = 1;
  finished_ = true;
}

void ScriptRunner::step(EditorContext& ctx, std::string& screenshotPath) {
  while (!finished_ && next_ < commands_.size()) {
    const Command& c = commands_[next_];
    bool done = false;
    try {
      done = run(ctx, c, screenshotPath);
    } catch (const std::exception& e) {
      fail(c, e.what());
      return;
    }
    if (!done) return;
    ++next_;
    started_ = false;
    // One command a frame: the edit it made reaches the live session before the next command
    // looks at the session (and a screenshot is captured before anything else changes).
    return;
  }
  if (next_ >= commands_.size()) finished_ = true;
}

bool ScriptRunner::run(EditorContext& ctx, const Command& c, std::string& screenshotPath) {
  const auto& w = c.words;
  auto arg = [&](size_t i) -> const std::string& {
    if (i >= w.size()) throw GlowError("\"" + w[0] + "\" needs more arguments");
    return w[i];
  };
  const double now = glfwGetTime();
  if (!started_) {
    started_ = true;
    waitUntil_ = now + (w[0] == "wait_seconds" ? scriptNumber(arg(1)) : kWaitTimeoutSeconds);
    framesLeft_ = w[0] == "wait_frames" ? scriptCount(arg(1)) : 0;
  }
  const std::string& cmd = w[0];
  if (cmd == "set") {
    // The same edit as `glow ... --set POINTER=VALUE` (io/preset_edit.h).
    const std::string label = file_ + ":" + std::to_string(c.line);
    const PresetEdit edit{arg(1), parseEditValue(arg(2), label)};
    ctx.document.apply(applyPresetEdit(ctx.document.scene(), edit, label));
    return true;
  }
  if (cmd == "display") {
    for (int i = 0; i < 6; ++i) {
      std::string name = kDisplayNames[i];
      std::transform(name.begin(), name.end(), name.begin(), ::tolower);
      if (name == arg(1)) {
        ctx.display.buffer = DisplayBuffer(i);
        return true;
      }
    }
    throw GlowError("unknown display buffer \"" + arg(1) + "\"");
  }
  if (cmd == "trade_plot") {
    ctx.tradePlotOpenRequest = arg(1) == "on";
    return true;
  }
  if (cmd == "overlay") {
    ctx.display.showStrands = arg(1) == "on";
    return true;
  }
  if (cmd == "select") {
    ctx.selection = {arg(1) == "strand" ? Selection::Kind::Strand : Selection::Kind::Mesh, size_t(scriptCount(arg(2)))};
    return true;
  }
  if (cmd == "wait_passes") {
    const auto frame = ctx.session->latestFrame();
    const LiveStatus status = ctx.session->status();
    if (status.errorGeneration == ctx.submittedGeneration && !status.error.empty()) throw GlowError(status.error);
    if (frame && frame->generation == ctx.submittedGeneration && !frame->preview &&
        (frame->samplesPerPixel >= scriptCount(arg(1)) || status.converged))
      return true;
    if (now > waitUntil_) throw GlowError("timed out waiting for " + arg(1) + " passes");
    return false;
  }
  if (cmd == "wait_frames") return framesLeft_-- <= 0;
  if (cmd == "wait_seconds") return now >= waitUntil_;
  if (cmd == "screenshot") {
    screenshotPath = arg(1);
    return true;
  }
  if (cmd == "save") return savePreset(ctx, arg(1)) || (fail(c, "save failed"), true);
  if (cmd == "open") {
    openPreset(ctx, arg(1));
    return true;
  }
  if (cmd == "new") {
    newDocument(ctx, /*askIfDirty=*/false);
    return true;
  }
  if (cmd == "add_mesh") {
    const ProceduralMesh kind = proceduralMeshOfKind(arg(1));
    const TriangleMesh geometry = buildProceduralMesh(kind);
    addMesh(ctx, newMesh(arg(1), kind, geometry), geometry);
    return true;
  }
  if (cmd == "drag_orbit") {
    ctx.scriptedDrag = {true, float(scriptNumber(arg(1))), float(scriptNumber(arg(2))), scriptCount(arg(3))};
    return true;
  }
  if (cmd == "drag_mesh") {
    if (ctx.selection.kind != Selection::Kind::Mesh || ctx.selection.index >= ctx.document.scene().meshes.size())
      throw GlowError("drag_mesh needs a selected mesh (select mesh N)");
    ctx.scriptedDrag = {true, float(scriptNumber(arg(2))), float(scriptNumber(arg(3))), scriptCount(arg(4)), arg(1)[0]};
    return true;
  }
  if (cmd == "release") {
    ctx.scriptedDrag = {};
    return true;
  }
  if (cmd == "export_film") {
    if (!ctx.exportJob.running() && !ctx.scriptExportStarted) {
      const auto frame = ctx.session->latestFrame();
      if (!frame || frame->preview || frame->generation != ctx.submittedGeneration) return false;
      ctx.scriptExportStarted = ctx.exportJob.startFilm(frame, arg(1));
      return false;
    }
    if (ctx.exportJob.running()) return false;
    ctx.scriptExportStarted = false;
    if (!ctx.errors.empty()) throw GlowError(ctx.errors.back());
    return true;
  }
  if (cmd == "undo") {
    ctx.document.undo();
    return true;
  }
  if (cmd == "redo") {
    ctx.document.redo();
    return true;
  }
  if (cmd == "export") {
    if (!ctx.exportJob.running() && !ctx.scriptExportStarted) {
      ExportRequest r;
      r.path = arg(1);
      r.samplesPerPixel = std::max(1, scriptCount(arg(2)));
      const ScriptSize size = scriptSize(arg(3));
      r.width = size.width;
      r.height = size.height;
      const auto frame = ctx.session->latestFrame();
      if (!frame || frame->generation != ctx.submittedGeneration) return false;  // stages of the newest edit
      ctx.scriptExportStarted = ctx.exportJob.start(ctx.session->latestStages(), r);
      return false;
    }
    if (ctx.exportJob.running()) return false;
    ctx.scriptExportStarted = false;
    if (!ctx.errors.empty()) throw GlowError(ctx.errors.back());
    return true;
  }
  if (cmd == "log") {
    const auto frame = ctx.session->latestFrame();
    const LiveStatus status = ctx.session->status();
    const Json line{{"label", arg(1)},
                    {"generation", ctx.submittedGeneration},
                    {"spp", frame ? frame->samplesPerPixel : 0},
                    {"frame_generation", frame ? frame->generation : 0},
                    {"preview", frame ? frame->preview : false},
                    {"restarts", status.restarts},
                    {"revision", ctx.document.revision()},
                    {"proxy", ctx.proxyShownLastFrame},
                    {"dirty", ctx.document.dirty()},
                    {"meshes", ctx.document.scene().meshes.size()},
                    {"studio", ctx.document.scene().environment.studio},
                    {"message", ctx.lastMessage},
                    {"errors", ctx.errors},
                    {"pipeline_error", status.error},
                    {"pid", static_cast<int64_t>(::getpid())},
                    {"recovery_offered", ctx.recoveryOffer.size()},
                    {"recovery_file", ctx.recovery ? ctx.recovery->path() : std::string()},
                    {"document", ctx.document.path()},
                    {"counters",
                     {{"mesh_loads", status.counters.meshLoads},
                      {"surface_builds", status.counters.surfaceBuilds},
                      {"material_builds", status.counters.materialBuilds},
                      {"view_builds", status.counters.viewBuilds},
                      {"environment_builds", status.counters.environmentBuilds},
                      {"strand_builds", status.counters.strandBuilds},
                      {"glow_solves", status.counters.glowSolves},
                      {"glow_light_builds", status.counters.glowLightBuilds},
                      {"render_builds", status.counters.renderBuilds}}}};
    std::cout << toJsonText(line) << std::endl;
    return true;
  }
  if (cmd == "frame_times") {
    const Json report{{"frames", ctx.frameTimesMs.size()},
                      {"median_ms", percentile(ctx.frameTimesMs, 0.5)},
                      {"p99_ms", percentile(ctx.frameTimesMs, 0.99)},
                      {"max_ms", percentile(ctx.frameTimesMs, 1.0)},
                      {"all_ms", ctx.frameTimesMs},
                      {"proxy_frames", ctx.proxyFrameMs.size()},
                      {"proxy_median_ms", percentile(ctx.proxyFrameMs, 0.5)},
                      {"proxy_p99_ms", percentile(ctx.proxyFrameMs, 0.99)},
                      {"proxy_cpu_median_ms", percentile(ctx.proxyCpuMs, 0.5)},
                      {"proxy_cpu_p99_ms", percentile(ctx.proxyCpuMs, 0.99)},
                      {"proxy_all_ms", ctx.proxyFrameMs}};
    writeFileAtomically(arg(1), [&](std::ostream& out) { out << toJsonText(report, 2) << "\n"; });
    std::cout << "frame times " << toJsonText(report) << std::endl;
    return true;
  }
  if (cmd == "autosave") {
    if (!ctx.recovery || !ctx.recovery->autosave(ctx.document))
      throw GlowError("autosave failed: " + (ctx.recovery ? ctx.recovery->error() : std::string("no recovery session")));
    return true;
  }
  if (cmd == "recovery") {
    if (arg(1) == "restore") restoreRecovery(ctx);
    else if (arg(1) == "discard") discardRecovery(ctx);
    else throw GlowError("recovery: expected restore or discard, got \"" + arg(1) + "\"");
    return true;
  }
  if (cmd == "max_samples") {
    ctx.liveSettings.maxSamples = scriptCount(arg(1));
    return true;
  }
  if (cmd == "reset_frame_times") {
    ctx.frameTimesMs.clear();
    ctx.proxyFrameMs.clear();
    ctx.proxyCpuMs.clear();
    return true;
  }
  if (cmd == "snapshot") {
    takeSnapshot(ctx);
    return true;
  }
  if (cmd == "compare") {
    // compare off|split|difference [A B]: A and B are snapshot numbers as labelled (#1, #2, ...)
    // or "live".
    SnapshotCompare& c = ctx.snapshots.compare;
    const std::string& mode = arg(1);
    if (mode == "off") c.mode = SnapshotCompare::Mode::Off;
    else if (mode == "split") c.mode = SnapshotCompare::Mode::Split;
    else if (mode == "difference") c.mode = SnapshotCompare::Mode::Difference;
    else throw GlowError("compare: \"" + mode + "\" is not off, split or difference");
    auto side = [&](const std::string& word) {
      if (word == "live") return -1;
      const auto& list = ctx.snapshots.list();
      for (size_t i = 0; i < list.size(); ++i)
        if (std::to_string(list[i].id) == word) return static_cast<int>(i);
      throw GlowError("compare: there is no snapshot #" + word);
    };
    if (w.size() > 2) c.a = side(arg(2));
    if (w.size() > 3) c.b = side(arg(3));
    if (w.size() > 4) c.gain = std::stod(arg(4));
    return true;
  }
  if (cmd == "divider") {
    ctx.snapshots.compare.divider = std::clamp(std::stod(arg(1)), 0.0, 1.0);
    return true;
  }
  if (cmd == "restore_snapshot") {
    const auto& list = ctx.snapshots.list();
    for (size_t i = 0; i < list.size(); ++i)
      if (std::to_string(list[i].id) == arg(1)) {
        restoreSnapshot(ctx, i);
        return true;
      }
    throw GlowError("restore_snapshot: there is no snapshot #" + arg(1));
  }
  if (cmd == "wedge_axis") {  // what "Wedge this" does, with the values given
    wedgeThis(ctx, WedgeAxisField::fromSpec(arg(1), arg(2)));
    return true;
  }
  if (cmd == "wedge_quality") {
    const std::string size = arg(1);
    ctx.wedge.width = std::stoi(size.substr(0, size.find('x')));
    ctx.wedge.height = std::stoi(size.substr(size.find('x') + 1));
    ctx.wedge.spp = std::stoi(arg(2));
    return true;
  }
  if (cmd == "wedge_start") {
    if (!startWedge(ctx)) throw GlowError(ctx.errors.back());
    return true;
  }
  if (cmd == "wait_wedge") {
    const auto sheet = ctx.wedgeJob.latest();
    if (sheet && !sheet->error.empty()) throw GlowError(sheet->error);
    if (sheet && !ctx.wedgeJob.running() && !sheet->running) {
      if (sheet->finished != sheet->points.size()) throw GlowError("the wedge stopped after " + std::to_string(sheet->finished) + " points");
      return true;
    }
    if (now > waitUntil_) throw GlowError("timed out waiting for the wedge");
    return false;
  }
  if (cmd == "wedge_adopt") {  // a click on cell N
    if (!adoptWedgeCell(ctx, std::stoul(arg(1)))) throw GlowError(ctx.errors.back());
    return true;
  }
  if (cmd == "wedge_export_png") {
    if (!exportWedgeSheet(ctx, arg(1))) throw GlowError(ctx.errors.back());
    return true;
  }
  if (cmd == "wedge_export_command") {
    if (!exportWedgeCommand(ctx, arg(1))) throw GlowError(ctx.errors.back());
    return true;
  }
  if (cmd == "quit") {
    ctx.quitRequested = true;
    finished_ = true;
    return true;
  }
  throw GlowError("unknown command " + cmd);
}

}  // namespace glow::ui
