// glow preset-reference: prints the preset key reference (the generated part of docs/preset.md).
#include <iostream>

#include "commands.h"
#include "common_options.h"
#include "io/preset_reference.h"

namespace glow::cli {

void addPresetReferenceCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("preset-reference", "Print every preset key with its type, range, default and meaning (Markdown)");
  auto common = addCommonOptions(*cmd);
  // The reference is the output itself: printed also with --quiet; --json wraps it.
  cmd->callback([common] {
    runReported("preset-reference", *common, [](Report& r) {
      if (r.json()) r.summary()["markdown"] = presetReferenceMarkdown();
      else std::cout << presetReferenceMarkdown();
    });
  });
}

}  // namespace glow::cli
