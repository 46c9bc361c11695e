#pragma once
// What the viewport shows of a rendered frame: one of its buffers through the display transform
// (exposure, tone curve, sRGB). Display only: changing any of these re-draws the frame on screen
// and never touches the render, so an exposure or tone-curve change shows within one UI frame
// and restarts nothing.
#include <cstdint>
#include <vector>

#include "pipeline/live_session.h"
#include "render/tonemap.h"

namespace glow::ui {

enum class DisplayBuffer { Beauty, Denoised, Albedo, Normal, Depth, Sharpness };
inline constexpr const char* kDisplayNames[] = {"Beauty", "Denoised", "Albedo", "Normal", "Depth", "Sharpness"};

struct ViewportDisplay {
  DisplayBuffer buffer = DisplayBuffer::Denoised;
  ToneCurve curve = ToneCurve::AcesFitted;
  bool showStrands = true;
  bool showRoots = true;
};

// Display-referred RGBA8 of one buffer of a frame, row-major from the top-left (the sharpness
// view has its own image, LiveSession::latestSharpnessView). `exposure` scales the beauty.
std::vector<uint8_t> displayPixels(const LiveFrame& frame, DisplayBuffer buffer, ToneCurve curve, double exposure);

}  // namespace glow::ui
