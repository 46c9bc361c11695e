// Time from an edit to the first updated pass, per edit kind, on the default scene with the live
// session's render threads running (issue 13's measurement). Not a Google Benchmark: each edit
// is submitted while the session is in the middle of accumulating, and the clock runs until the
// session publishes a frame of the edited scene (the preview, then the first full-resolution
// pass). The same source builds against the tree before the stage split (GLOW_LIVE_BASELINE,
// scripts/live-edit-bench.sh builds both), so "before" and "after" come from one run.
//
//   live_edit_bench [--reps N] [--label NAME] [--render-niceness K]
//
// Prints one JSON line per measurement and a summary line per edit kind (medians). Besides the
// wall time it records the process's CPU time from the edit to the first full pass: the work
// the edit really cost; on two idle cores the wall time would be at least half of it.
//
// The live session runs its render threads at nice 19, so the editor's UI thread always wins.
// On a machine other jobs keep busy, a nice-19 thread gets almost nothing (5 % of a core beside
// a load of 16), which would measure the other jobs, not the edit; the targets are for an idle
// machine, where niceness changes nothing. So the bench puts the render threads back at nice K
// (default 0; needs root to lower a niceness) every time it polls: oneTBB's workers are lowered
// again each time they re-enter the session's arena. --render-niceness 19 measures as the
// editor runs.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include <sys/resource.h>
#include <time.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "io/preset.h"
#include "pipeline/live_session.h"
#include "render/camera.h"
#include "scene/camera_moves.h"
#ifndef GLOW_LIVE_BASELINE
#include "viewport/display_image.h"
#endif

namespace {

using namespace glow;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

double cpuMs(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}
double processCpuMs() { return cpuMs(CLOCK_PROCESS_CPUTIME_ID); }
double threadCpuMs() { return cpuMs(CLOCK_THREAD_CPUTIME_ID); }

int gRenderNiceness = 0;

// Every thread of this process at gRenderNiceness (see the top of the file).
void setRenderNiceness() {
  std::error_code error;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", error))
    setpriority(PRIO_PROCESS, static_cast<id_t>(std::atoi(task.path().filename().c_str())), gRenderNiceness);
}

// Polling sleep: the render threads keep the niceness the bench asked for.
void pollPause(int milliseconds) {
  setRenderNiceness();
  std::this_thread::sleep_for(std::chrono::milliseconds(milliseconds));
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

struct EditKind {
  const char* name;
  std::function<void(Scene&, int)> apply;  // the rep's edit (alternating, so the scene oscillates)
};

const std::vector<EditKind>& editKinds() {
  static const std::vector<EditKind> kinds = {
      {"exposure", [](Scene& s, int rep) { s.camera.exposure_ev = rep % 2 ? 0.0 : 1.0; }},
      // One orbit step of a middle-button drag: 10 pixels at the viewport's 0.008 rad/pixel.
      {"camera_orbit_step", [](Scene& s, int rep) { s.camera = orbitCamera(s.camera, rep % 2 ? -0.08 : 0.08, 0.0); }},
      {"material", [](Scene& s, int rep) { std::get<ConductorMaterial>(s.meshes[1].material).roughness = rep % 2 ? 0.3 : 0.45; }},
      {"strand_count", [](Scene& s, int rep) { s.meshes[1].strands.count = rep % 2 ? 400 : 440; }},
      {"alpha0", [](Scene& s, int rep) { s.discharge.alpha0 = rep % 2 ? 100.0 : 110.0; }},
      {"mesh_transform", [](Scene& s, int rep) { s.meshes[1].transform.translate.x = rep % 2 ? -1.9 : -1.85; }},
  };
  return kinds;
}

struct Measurement {
  double previewMs = -1.0;  // first frame of the edited scene (any resolution)
  double fullMs = -1.0;     // first full-resolution frame of the edited scene
  double fullCpuMs = -1.0;  // the process's CPU time until then
  double displayMs = -1.0;  // display-only edits: the UI's re-display of the frame on screen
  double displayCpuMs = -1.0;  // the same in the CPU time of the thread that does it
  double updateMs = -1.0;   // the worker's stage update for the edit (StageTimings::renderMs)
  uint64_t restarts = 0;    // accumulations the edit started (-1: not reported by this build)
  bool reported = false;
};

// Waits (polling every millisecond) for the session to show the edited scene.
Measurement measure(LiveSession& session, const Scene& edited) {
  Measurement m;
#ifndef GLOW_LIVE_BASELINE
  const uint64_t restartsBefore = session.status().restarts;
#endif
  const auto t0 = Clock::now();
  const double cpu0 = processCpuMs();
  const uint64_t g = session.submit(edited);
  for (;;) {
    const auto f = session.latestFrame();
    if (f && f->generation == g) {
      if (m.previewMs < 0.0) m.previewMs = msSince(t0);
      if (!f->preview) {
        m.fullMs = msSince(t0);
        m.fullCpuMs = processCpuMs() - cpu0;
        break;
      }
    }
    pollPause(1);
  }
#ifndef GLOW_LIVE_BASELINE
  m.restarts = session.status().restarts - restartsBefore;
  m.reported = true;
  // What the viewport does for a display-only edit: the frame on screen, through the new
  // exposure, in the UI thread.
  const auto d0 = Clock::now();
  const double c0 = threadCpuMs();
  const auto pixels = ui::displayPixels(*session.latestFrame(), ui::DisplayBuffer::Denoised,
                                        ColourConfig::active()->displayTransform("", ""), exposureScale(edited.camera));
  m.displayCpuMs = threadCpuMs() - c0;
  m.displayMs = msSince(d0);
  if (pixels.empty()) m.displayMs = m.displayCpuMs = -1.0;
  m.updateMs = session.status().timings.renderMs;
#endif
  return m;
}

// Waits until the session has shown `passes` more full-resolution passes of generation `g`.
void waitForPasses(LiveSession& session, uint64_t g, int passes) {
  int start = -1;
  for (;;) {
    const auto f = session.latestFrame();
    if (f && f->generation == g && !f->preview) {
      if (start < 0) start = f->samplesPerPixel;
      if (f->samplesPerPixel >= start + passes) return;
    }
    pollPause(2);
  }
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 5;
  std::string label =
#ifdef GLOW_LIVE_BASELINE
      "before";
#else
      "after";
#endif
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--reps")) reps = std::max(1, std::atoi(argv[i + 1]));
    if (!std::strcmp(argv[i], "--label")) label = argv[i + 1];
    if (!std::strcmp(argv[i], "--render-niceness")) gRenderNiceness = std::clamp(std::atoi(argv[i + 1]), -20, 19);
  }
  const LoadedScene loaded = loadScene(std::string(GLOW_RESOURCE_DIR) + "/default.json");
  Scene scene = loaded.scene;

  // The editor's edit detection: before, the whole preset serialised (presetToText) three times
  // a UI frame (submit check, window title, status bar); after, one revision number compared.
  std::vector<double> serialise;
  for (int i = 0; i < 50; ++i) {
    const auto t0 = Clock::now();
    const std::string text = presetToText(scene);
    serialise.push_back(msSince(t0));
    if (text.empty()) return 1;
  }
  std::printf("%s\n", nlohmann::json{{"label", label}, {"preset_to_text_ms", median(serialise)}, {"render_niceness", gRenderNiceness}}
                          .dump()
                          .c_str());
  std::fflush(stdout);

  LiveSession session;  // the editor's settings: 1/4 preview, one sample a pass, denoised
  uint64_t g = session.submit(scene);
  waitForPasses(session, g, 2);  // the render threads are running: passes keep coming

  nlohmann::json summary = nlohmann::json::array();
  for (const EditKind& kind : editKinds()) {
    std::vector<double> preview, full, fullCpu, display;
    std::vector<uint64_t> restarts;
    for (int rep = 0; rep < reps; ++rep) {
      kind.apply(scene, rep);
      const Measurement m = measure(session, scene);
      preview.push_back(m.previewMs);
      full.push_back(m.fullMs);
      fullCpu.push_back(m.fullCpuMs);
      if (m.displayMs >= 0.0) display.push_back(m.displayMs);
      restarts.push_back(m.restarts);
      nlohmann::json line{{"label", label}, {"edit", kind.name}, {"rep", rep}, {"first_frame_ms", m.previewMs},
                          {"first_full_pass_ms", m.fullMs}, {"first_full_pass_cpu_ms", m.fullCpuMs}};
      if (m.reported) line["restarts"] = m.restarts;
      if (m.displayMs >= 0.0) line["display_ms"] = m.displayMs;
      if (m.displayCpuMs >= 0.0) line["display_cpu_ms"] = m.displayCpuMs;
      if (m.updateMs >= 0.0) line["stage_update_ms"] = m.updateMs;
      std::printf("%s\n", line.dump().c_str());
      std::fflush(stdout);
      // Let it accumulate again before the next edit, as a user pausing to look would.
      waitForPasses(session, session.latestFrame()->generation, 1);
    }
    nlohmann::json s{{"label", label},
                     {"summary", kind.name},
                     {"reps", reps},
                     {"median_first_frame_ms", median(preview)},
                     {"median_first_full_pass_ms", median(full)},
                     {"median_first_full_pass_cpu_ms", median(fullCpu)}};
#ifndef GLOW_LIVE_BASELINE
    s["restarts_per_edit"] = *std::max_element(restarts.begin(), restarts.end());
    s["median_display_ms"] = median(display);
    const StageCounters c = session.status().counters;
    s["counters_after"] = {{"surface_builds", c.surfaceBuilds}, {"strand_builds", c.strandBuilds},
                           {"glow_solves", c.glowSolves},       {"render_builds", c.renderBuilds}};
#else
    s["restarts_per_edit"] = 1;  // before the split every submitted scene restarted the render
    const StageCounters c = session.status().counters;
    s["counters_after"] = {{"strand_builds", c.strandBuilds}, {"glow_solves", c.glowSolves}, {"render_builds", c.renderBuilds}};
#endif
    std::printf("%s\n", s.dump().c_str());
    std::fflush(stdout);
  }
  return 0;
}
