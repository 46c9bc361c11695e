#include "editor/trade_job.h"

#include "pipeline/background_priority.h"
#include "pipeline/scene_glow.h"

namespace glow::ui {

namespace {

TradePhysics physicsOf(const SceneStages& stages, const std::vector<DischargeSettings>& settings) {
  TradePhysics p;
  p.strandsVersion = stages.versions.strands;
  p.settings = settings;
  for (DischargeSettings& s : p.settings) s.solver = SolverSettings{};
  return p;
}

}  // namespace

TradeJob::~TradeJob() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  generation_.fetch_add(1);
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void TradeJob::request(std::shared_ptr<const SceneStages> stages) {
  if (!stages || !stages->glow || !stages->strands) return;
  std::lock_guard lock(mutex_);
  if (stages == requested_) return;
  requested_ = pending_ = std::move(stages);
  generation_.fetch_add(1);
  if (!thread_.joinable()) thread_ = std::thread([this] { runInBackground([this] { run(); }); });
  wake_.notify_all();
}

std::shared_ptr<const MeasuredTrade> TradeJob::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

void TradeJob::run() {
  TradePhysics measured;
  for (;;) {
    std::shared_ptr<const SceneStages> stages;
    uint64_t generation = 0;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || pending_; });
      if (stop_) return;
      stages = std::move(pending_);
      pending_.reset();
      generation = generation_.load();
    }
    try {
      measure(*stages, generation, measured);
    } catch (...) {  // the trade is an aid: a failure (out of memory) leaves the last one up
      measuring_ = false;
    }
  }
}

void TradeJob::measure(const SceneStages& stages, uint64_t generation, TradePhysics& measured) {
  const std::vector<DischargeSettings> settings = strandSettings(*stages.strands, resolveDischarge(stages.scene));
  TradePhysics physics = physicsOf(stages, settings);
  std::shared_ptr<const MeasuredTrade> last = latest();
  // Only the solver changed: the same candidates, re-marked for the scene's own choice when it
  // is one of them (otherwise its own point has to be measured: everything is, again).
  if (last && physics == measured && !settings.empty()) {
    auto copy = std::make_shared<MeasuredTrade>(*last);
    if (markCurrent(copy->trade, ownSolver(*stages.glow, settings))) {
      copy->glowVersion = stages.versions.glow;
      std::lock_guard lock(mutex_);
      latest_ = std::move(copy);
      return;
    }
  }
  measuring_ = true;
  auto result = std::make_shared<MeasuredTrade>();
  result->trade = measureSolveTrade(*stages.glow, settings, options_,
                                    [&] { return generation_.load() != generation; });
  result->glowVersion = stages.versions.glow;
  measuring_ = false;
  if (!result->trade.complete) return;  // a newer scene is pending
  measured = std::move(physics);
  std::lock_guard lock(mutex_);
  latest_ = std::move(result);
}

}  // namespace glow::ui
