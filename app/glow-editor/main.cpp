// glow-editor [PRESET] [--script FILE]: the look-development editor (the product's main job).
#include <CLI/CLI.hpp>

#include "core/build_info.h"
#include "editor/editor_app.h"

int main(int argc, char** argv) {
  CLI::App app{"glow-editor: interactive look development of glow discharge"};
  app.set_version_flag("--version", glow::buildDescription("glow-editor"), "Print the version and build options");
  glow::ui::EditorOptions options;
  app.add_option("preset", options.preset, "Preset to open (default: the default scene)");
  app.add_option("--script", options.script, "Run a script of editor commands (see docs/editor.md), then quit");
  app.add_option("--size", [&](const CLI::results_t& r) {
    const std::string s = r.at(0);
    options.width = std::stoi(s.substr(0, s.find('x')));
    options.height = std::stoi(s.substr(s.find('x') + 1));
    return true;
  }, "Window size WxH (default 1600x900)");
  CLI11_PARSE(app, argc, argv);
  return glow::ui::runEditor(options);
}
