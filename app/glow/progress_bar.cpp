#include "progress_bar.h"

#include <cstdio>

namespace glow::cli {

void ProgressBar::update(const FinalRenderProgress& p) {
  const double rate = p.seconds > 0.0 ? p.samples / p.seconds : 0.0;
  if (terminal_) {
    const int width = 30, filled = static_cast<int>(p.fraction * width);
    std::fprintf(stderr, "\r%s [%s%s] %3.0f%%  %lld spp  %.1f s  %.2f Msamples/s ", label_.c_str(),
                 std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), 100.0 * p.fraction,
                 static_cast<long long>(p.spp), p.seconds, rate * 1e-6);
    std::fflush(stderr);
  } else if (static_cast<int>(p.fraction * 10) > lastDecile_) {
    lastDecile_ = static_cast<int>(p.fraction * 10);
    std::fprintf(stderr, "%s: %3.0f%% %lld spp %.1f s %.2f Msamples/s\n", label_.c_str(), 100.0 * p.fraction,
                 static_cast<long long>(p.spp), p.seconds, rate * 1e-6);
  }
}

void ProgressBar::finish() {
  if (terminal_) std::fprintf(stderr, "\n");
}

}  // namespace glow::cli
