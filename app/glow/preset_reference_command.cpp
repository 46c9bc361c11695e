// glow preset-reference: prints the preset key reference (the generated part of docs/preset.md).
#include <iostream>

#include "commands.h"
#include "io/preset_reference.h"

namespace glow::cli {

void addPresetReferenceCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("preset-reference", "Print every preset key with its type, range, default and meaning (Markdown)");
  cmd->callback([] { std::cout << presetReferenceMarkdown(); });
}

}  // namespace glow::cli
