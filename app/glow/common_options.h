#pragma once
// Options shared by the subcommands, declared once so they read and behave the same everywhere.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "io/preset_edit.h"

namespace glow::cli {

// `--set /json/pointer=VALUE`, repeatable, on every subcommand that reads a preset: each edit is
// applied in order after the preset is read (before the subcommand's own options, which win) and
// validated exactly like a load (io/preset_edit.h), so a bad one names the pointer, the JSON path
// and the allowed range.
struct PresetEditOptions {
  std::vector<std::string> assignments;
  std::vector<PresetEdit> edits() const;
};
void addPresetEditOption(CLI::App& cmd, PresetEditOptions& options);

// How long to render and how big: --spp, --time, --resolution (glow render and glow wedge).
struct RenderQualityOptions {
  std::optional<int64_t> spp;
  std::optional<double> seconds;
  std::string resolution;  // WxH, empty: the preset's
  // Applies --resolution to `scene` and returns the target samples per pixel: --spp, else the
  // preset's render.spp, except that --time alone renders until the time is up (2^20 at most).
  int64_t apply(Scene& scene) const;
};
void addRenderQualityOptions(CLI::App& cmd, RenderQualityOptions& options);

}  // namespace glow::cli
