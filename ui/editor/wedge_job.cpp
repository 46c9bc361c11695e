#include "editor/wedge_job.h"

#include <sstream>

#include "pipeline/background_priority.h"
#include "pipeline/wedge_manifest.h"
#include "render/camera.h"
#include "render/denoiser.h"

namespace glow::ui {

namespace {

// The request as glow wedge's plan: the base scene at the preview size and sample budget.
WedgePlan planOf(const WedgeRequest& r) {
  WedgePlan plan;
  plan.presetName = r.presetName;
  plan.base = r.base;
  plan.base.render.width = r.width;
  plan.base.render.height = r.height;
  plan.spp = r.seconds ? (int64_t{1} << 20) : r.spp;
  plan.base.render.spp = plan.spp;
  plan.seconds = r.seconds;
  plan.axes = r.axes;
  plan.combination = r.combination;
  return plan;
}

std::string shellQuoted(const std::string& word) {
  if (!word.empty() && word.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_/.:=,+-") ==
                           std::string::npos)
    return word;
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string WedgeAxisField::spec() const {
  if (mode == Mode::List) return list;
  return std::string(mode == Mode::Lin ? "lin:" : "log:") + formatWedgeValue(Json(from)) + ":" +
         formatWedgeValue(Json(to)) + ":" + std::to_string(count);
}

WedgeAxisField WedgeAxisField::fromSpec(const std::string& pointer, const std::string& spec) {
  WedgeAxisField axis;
  axis.pointer = pointer;
  axis.list = spec;
  const bool lin = spec.starts_with("lin:"), log = spec.starts_with("log:");
  if (!lin && !log) return axis;
  // A range that does not read as A:B:N stays a list, so Render reports it as --vary would.
  std::istringstream in(spec.substr(4));
  std::string from, to, count;
  if (!std::getline(in, from, ':') || !std::getline(in, to, ':') || !std::getline(in, count) || count.find(':') != std::string::npos)
    return axis;
  try {
    size_t used = 0;
    axis.from = std::stod(from, &used);
    if (used != from.size()) return axis;
    axis.to = std::stod(to, &used);
    if (used != to.size()) return axis;
    axis.count = std::stoi(count, &used);
    if (used != count.size()) return axis;
  } catch (const std::exception&) {
    return axis;
  }
  axis.mode = lin ? Mode::Lin : Mode::Log;
  return axis;
}

WedgeJob::~WedgeJob() {
  cancel();
  if (thread_.joinable()) thread_.join();
}

void WedgeJob::cancel() { generation_.fetch_add(1); }

std::shared_ptr<const WedgeSheet> WedgeJob::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

void WedgeJob::publish(std::shared_ptr<const WedgeSheet> sheet) {
  std::lock_guard lock(mutex_);
  latest_ = std::move(sheet);
}

void WedgeJob::start(WedgeRequest request) {
  const WedgePlan plan = planOf(request);
  auto sheet = std::make_shared<WedgeSheet>();
  sheet->points = expandWedge(plan.axes, plan.combination);
  std::vector<Scene> scenes;
  for (const WedgePoint& p : sheet->points) {
    Scene s = plan.base;
    for (const PresetEdit& e : p.edits) s = applyPresetEdit(s, e, "wedge " + e.text() + " (point " + std::to_string(p.index) + ")");
    scenes.push_back(std::move(s));
  }
  cancel();
  if (thread_.joinable()) thread_.join();
  sheet->id = nextId_++;
  sheet->request = std::move(request);
  sheet->plan = wedgePlanJson(plan);
  sheet->done.assign(sheet->points.size(), false);
  ContactSheet layout = wedgeContactSheetLayout(sheet->plan, sheet->points);
  sheet->image = composeContactSheet(layout);
  sheet->geometry = contactSheetGeometry(layout);
  publish(sheet);
  running_ = true;
  const uint64_t generation = generation_.load();
  thread_ = std::thread([this, sheet, scenes = std::move(scenes), generation]() mutable {
    runInBackground([&] { run(sheet, std::move(scenes), generation); });
    running_ = false;
  });
}

void WedgeJob::run(std::shared_ptr<WedgeSheet> sheet, std::vector<Scene> scenes, uint64_t generation) {
  ContactSheet layout = wedgeContactSheetLayout(sheet->plan, sheet->points);
  WedgeRenderer renderer;
  FinalRenderRequest request;
  request.spp = sheet->plan["spp"].get<int64_t>();
  request.seconds = sheet->request.seconds;
  request.cancel = CancelToken{&generation_, generation};
  auto next = std::make_shared<WedgeSheet>(*sheet);
  try {
    for (size_t k : wedgeRenderOrder(scenes)) {
      const WedgePointRender r = renderer.render(scenes[k], request);
      if (r.render.cancelled) {
        next->running = false;
        publish(std::make_shared<const WedgeSheet>(*next));
        return;
      }
      DenoisedImage denoised;
      if (scenes[k].render.denoise) denoised = denoise(denoiserInput(r.render.film), scenes[k].render.denoiser);
      layout.cells[k].image = wedgeCellImage(r.render.film, denoised.rgb, exposureScale(scenes[k].camera));
      next->done[k] = true;
      ++next->finished;
      next->image = composeContactSheet(layout);
      next->geometry = contactSheetGeometry(layout);
      publish(std::make_shared<const WedgeSheet>(*next));
    }
  } catch (const std::exception& e) {
    next->error = e.what();
  }
  next->running = false;
  publish(std::make_shared<const WedgeSheet>(*next));
}

std::string wedgeCommandLine(const WedgeRequest& request, const std::string& presetPath, const Scene& savedScene,
                             const std::string& outDir) {
  if (presetPath.empty())
    throw GlowError("the scene has never been saved: save the preset first, so the command line has a file to read");
  std::string cmd = "glow wedge " + shellQuoted(presetPath);
  for (const PresetEdit& e : presetDifferences(presetToJson(savedScene), presetToJson(request.base)))
    cmd += " --set " + shellQuoted(e.text());
  for (const WedgeAxis& a : request.axes) cmd += " --vary " + shellQuoted(a.pointer + "=" + a.spec);
  if (request.combination == WedgeCombination::Zip) cmd += " --zip";
  cmd += " --resolution " + std::to_string(request.width) + "x" + std::to_string(request.height);
  cmd += request.seconds ? " --time " + formatWedgeValue(Json(*request.seconds)) : " --spp " + std::to_string(request.spp);
  return cmd + " -o " + shellQuoted(outDir);
}

}  // namespace glow::ui
