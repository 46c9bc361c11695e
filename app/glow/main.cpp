// glow: the headless command line. Thin: parse, call the engine, report.
#include <iostream>

#include "commands.h"
#include "core/build_info.h"
#include "core/error.h"

int main(int argc, char** argv) {
  CLI::App app{"glow: look development of glow discharge (headless)"};
  app.set_version_flag("--version", glow::buildDescription("glow"), "Print the version and build options");
  app.require_subcommand(1);
  glow::cli::addStrandsCommand(app);
  glow::cli::addPresetReferenceCommand(app);
  glow::cli::addPresetSchemaCommand(app);
  glow::cli::addSolveCommand(app);
  glow::cli::addRenderCommand(app);
  glow::cli::addExportVdbCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints the message (naming the option); a malformed command line exits with 2, as
    // docs/cli.md says, whatever CLI11's own code for the kind of error.
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const glow::GlowError& e) {
    std::cerr << "glow: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
