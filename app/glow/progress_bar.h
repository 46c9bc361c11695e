#pragma once
// Progress on stderr: a redrawn bar on a terminal, a plain line per 10% otherwise (logs, farms).
#include <string>

#include "pipeline/final_render.h"

namespace glow::cli {

class ProgressBar {
 public:
  // `label` starts every plain line ("glow render", "glow wedge: point 3/16").
  ProgressBar(std::string label, bool terminal) : label_(std::move(label)), terminal_(terminal) {}
  void update(const FinalRenderProgress& p);
  void finish();

 private:
  std::string label_;
  bool terminal_;
  int lastDecile_ = -1;
};

}  // namespace glow::cli
