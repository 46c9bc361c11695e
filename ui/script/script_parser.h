#pragma once
// The editor's script language (script_runner.h lists the commands): one command a line, '#'
// starts a comment, `set` keeps the rest of its line as one JSON value. Parsing needs no window,
// so a script's mistakes (an unknown command, a missing or malformed argument) are reported with
// file and line before the editor opens, and unit-tested.
#include <cstddef>
#include <string>
#include <vector>

namespace glow::ui {

struct ScriptCommand {
  size_t line = 0;
  std::vector<std::string> words;  // the command, then its arguments
  const std::string& name() const { return words.front(); }
};

// Throws GlowError "FILE:LINE: ..." for an unknown command, a wrong number of arguments, or an
// argument that is not what the command takes (a count, a number, WxH, on|off, mesh|strand, G|R|S).
std::vector<ScriptCommand> parseScript(const std::string& text, const std::string& file);

// Argument readers for the runner; the parser has already checked them.
int scriptCount(const std::string& word);      // an integer >= 0
double scriptNumber(const std::string& word);  // a finite number
struct ScriptSize {
  int width = 0, height = 0;
};
ScriptSize scriptSize(const std::string& word);  // WxH, each in [1, 16384]

}  // namespace glow::ui
