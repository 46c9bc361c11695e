#pragma once
// Subcommands of the headless `glow` program; each lives in its own <name>_command.cpp.
#include <CLI/CLI.hpp>

#include <string>

#include "core/error.h"

namespace glow::cli {

void addStrandsCommand(CLI::App& app);
void addPresetReferenceCommand(CLI::App& app);
void addPresetSchemaCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addSolveCommand(CLI::App& app);
void addWedgeCommand(CLI::App& app);    // and wedge-merge
void addMergeCommand(CLI::App& app);
void addExportVdbCommand(CLI::App& app);

// Runs the stages of a scene loaded from `input`; a GlowError they throw (a memory refusal, an
// unusable setting) is prefixed with the file, so every error names it (issue 19).
template <class F>
auto forScene(const std::string& input, F&& stages) -> decltype(stages()) {
  try {
    return stages();
  } catch (const GlowError& e) {
    const std::string what = e.what();
    if (what.rfind(input, 0) == 0) throw;
    throw GlowError(input + ": " + what);
  }
}

}  // namespace glow::cli
