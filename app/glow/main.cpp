// glow: the headless command line. Thin: parse, call the engine, report.
#include <iostream>

#include "commands.h"
#include "core/error.h"

int main(int argc, char** argv) {
  CLI::App app{"glow: look development of glow discharge (headless)"};
  app.require_subcommand(1);
  glow::cli::addStrandsCommand(app);
  glow::cli::addPresetReferenceCommand(app);
  glow::cli::addSolveCommand(app);
  glow::cli::addRenderCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const glow::GlowError& e) {
    std::cerr << "glow: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
