// glow preset-schema: prints the preset's JSON Schema, generated from the reader's field lists.
#include <iostream>

#include "commands.h"
#include "common_options.h"
#include "io/preset_schema.h"

namespace glow::cli {

void addPresetSchemaCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "preset-schema", "Print the preset's JSON Schema (draft 2020-12), generated from the same field lists as the reader");
  auto common = addCommonOptions(*cmd);
  cmd->callback([common] {
    runReported("preset-schema", *common, [](Report& r) {
      if (r.json()) r.summary()["schema"] = presetJsonSchema();
      else std::cout << presetJsonSchema().dump(2) << "\n";
    });
  });
}

}  // namespace glow::cli
