// glow-editor [PRESET] [--script FILE] [--size WxH] [--no-recovery] [--background-nice N]: the
// look-development editor (the product's main job).
#include <CLI/CLI.hpp>

#include "common/guard.h"
#include "common/cli_values.h"
#include "core/build_info.h"
#include "editor/editor_app.h"
#include "pipeline/background_priority.h"

int main(int argc, char** argv) {
  return glow::app::runGuarded("glow-editor", [&] {
    CLI::App app{"glow-editor: interactive look development of glow discharge"};
    app.set_version_flag("--version", glow::buildDescription("glow-editor"), "Print the version and build options");
    glow::ui::EditorOptions options;
    std::string size;
    int backgroundNice = glow::backgroundNiceness();
    app.add_option("preset", options.preset, "Preset to open (default: the default scene)");
    app.add_option("--script", options.script, "Run a script of editor commands (see docs/editor.md), then quit");
    app.add_option("--size", size, "Window size WxH (default 1600x900)")->check(glow::app::sizeValidator(64, 16384));
    app.add_flag("--no-recovery", options.ignoreRecovery,
                 "Do not offer to restore the recovery file of a session that ended without saving");
    app.add_option("--background-nice", backgroundNice,
                   "Niceness of the background renders and solves, 0 .. 19 (default 19: the window stays responsive)")
        ->check(CLI::Range(0, 19));
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      return app.exit(e) == 0 ? 0 : 2;  // a malformed command line, as for glow (docs/cli.md)
    }
    if (!size.empty()) {
      const glow::app::Size2 s = *glow::app::parseSize(size, 64, 16384);
      options.width = s.width;
      options.height = s.height;
    }
    glow::setBackgroundNiceness(backgroundNice);
    return glow::ui::runEditor(options);
  });
}
