// glow: the headless command line. Thin: parse, call the engine, report.
#include <csignal>

#include "commands.h"
#include "common/guard.h"
#include "core/build_info.h"
#include "core/interrupt.h"

int main(int argc, char** argv) {
  // SIGINT/SIGTERM only set a flag; the write paths clean up and the process then ends by the
  // signal. A file-size limit (ulimit -f) makes a write fail with EFBIG instead of killing us.
  glow::installInterruptHandlers();
  std::signal(SIGXFSZ, SIG_IGN);
  return glow::app::runGuarded("glow", [&] {
    CLI::App app{"glow: look development of glow discharge (headless)"};
    app.set_version_flag("--version", glow::buildDescription("glow"), "Print the version and build options");
    app.require_subcommand(1);
    glow::cli::addStrandsCommand(app);
    glow::cli::addPresetReferenceCommand(app);
    glow::cli::addPresetSchemaCommand(app);
    glow::cli::addSolveCommand(app);
    glow::cli::addRenderCommand(app);
    glow::cli::addMergeCommand(app);
    glow::cli::addWedgeCommand(app);
    glow::cli::addExportVdbCommand(app);
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      // CLI11 prints the message (naming the option); a malformed command line exits with 2, as
      // docs/cli.md says, whatever CLI11's own code for the kind of error.
      return app.exit(e) == 0 ? 0 : 2;
    }
    return 0;
  });
}
