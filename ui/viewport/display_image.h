#pragma once
// What the viewport shows of a rendered frame: one of its buffers through the display transform
// (exposure, then an OpenColorIO display and view, render/colour_config.h). Display only:
// changing any of these re-draws the frame on screen and never touches the render, so an exposure
// or view change shows within one UI frame and restarts nothing.
#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/live_session.h"
#include "render/colour_config.h"

namespace glow::ui {

enum class DisplayBuffer { Beauty, Denoised, Albedo, Normal, Depth, Sharpness };
inline constexpr const char* kDisplayNames[] = {"Beauty", "Denoised", "Albedo", "Normal", "Depth", "Sharpness"};

struct ViewportDisplay {
  DisplayBuffer buffer = DisplayBuffer::Denoised;
  // The OpenColorIO display and view of the beauty; empty: the config's defaults ($OCIO, else
  // the built-in sRGB / ACES 1.0 - SDR Video).
  std::string display, view;
  bool showStrands = true;
  bool showRoots = true;
};

// Display-referred RGBA8 of one buffer of a frame, row-major from the top-left (the sharpness
// view has its own image, LiveSession::latestSharpnessView). `exposure` scales the beauty, which
// then goes through `display` (the transform the quick-look PNG uses); the feature buffers go
// through fixed maps (albedo through the sRGB curve, normals and depth as data).
std::vector<uint8_t> displayPixels(const LiveFrame& frame, DisplayBuffer buffer, const DisplayTransform& display,
                                   double exposure);

}  // namespace glow::ui
