#pragma once
// Subcommands of the headless `glow` program; each lives in its own <name>_command.cpp.
#include <CLI/CLI.hpp>

namespace glow::cli {

void addStrandsCommand(CLI::App& app);
void addPresetReferenceCommand(CLI::App& app);
void addPresetSchemaCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addSolveCommand(CLI::App& app);
void addExportVdbCommand(CLI::App& app);

}  // namespace glow::cli
