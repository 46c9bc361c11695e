#pragma once
// The speed-versus-accuracy trade of the scene on screen (discharge/solve_trade.h), measured on a
// thread of its own at background priority. The UI hands it the stages it shows every frame and
// reads the newest trade; it never waits. A new scene cancels the measurement in flight. A trade
// stays valid across edits of the solver alone (the candidates are the same; only which one is
// the scene's own changes), so choosing a point re-measures nothing.
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "discharge/solve_trade.h"
#include "pipeline/stage_cache.h"

namespace glow::ui {

struct MeasuredTrade {
  SolveTrade trade;
  uint64_t glowVersion = 0;  // the glow stage it is the trade of (or of the same physics)
};

// What a trade depends on: the strands and every strand's discharge settings but the solver's.
struct TradePhysics {
  uint64_t strandsVersion = 0;
  std::vector<DischargeSettings> settings;
  bool operator==(const TradePhysics&) const = default;
};

class TradeJob {
 public:
  explicit TradeJob(TradeOptions options = {}) : options_(std::move(options)) {}
  ~TradeJob();
  TradeJob(const TradeJob&) = delete;
  TradeJob& operator=(const TradeJob&) = delete;

  // The trade of these stages is wanted; returns at once. The same stages again cost nothing.
  void request(std::shared_ptr<const SceneStages> stages);
  std::shared_ptr<const MeasuredTrade> latest() const;
  bool measuring() const { return measuring_.load(); }

 private:
  void run();
  // One request: re-marks the last trade when only the solver changed, else measures anew.
  void measure(const SceneStages& stages, uint64_t generation, TradePhysics& measured);

  TradeOptions options_;
  std::thread thread_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::shared_ptr<const SceneStages> pending_, requested_;
  std::shared_ptr<const MeasuredTrade> latest_;
  std::atomic<uint64_t> generation_{0};  // bumped by every new request: the one in flight stops
  std::atomic<bool> measuring_{false};
  bool stop_ = false;
};

}  // namespace glow::ui
