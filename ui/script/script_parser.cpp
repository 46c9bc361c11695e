#include "script/script_parser.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"

namespace glow::ui {

namespace {

// What each argument of a command must be.
enum class Arg { Text, Count, Number, Size, OnOff, Kind, Gizmo, Json };

struct Signature {
  const char* name;
  std::vector<Arg> args;
  size_t optional = 0;  // how many of the last args may be left out
};

const std::vector<Signature>& signatures() {
  static const std::vector<Signature> s = {
      {"set", {Arg::Text, Arg::Json}},
      {"display", {Arg::Text}},
      {"overlay", {Arg::OnOff}},
      {"trade_plot", {Arg::OnOff}},
      {"select", {Arg::Kind, Arg::Count}},
      {"wait_passes", {Arg::Count}},
      {"wait_frames", {Arg::Count}},
      {"wait_seconds", {Arg::Number}},
      {"screenshot", {Arg::Text}},
      {"save", {Arg::Text}},
      {"open", {Arg::Text}},
      {"new", {}},
      {"add_mesh", {Arg::Text}},
      {"undo", {}},
      {"redo", {}},
      {"export", {Arg::Text, Arg::Count, Arg::Size}},
      {"export_film", {Arg::Text}},
      {"drag_orbit", {Arg::Number, Arg::Number, Arg::Count}},
      {"drag_mesh", {Arg::Gizmo, Arg::Number, Arg::Number, Arg::Count}},
      {"release", {}},
      {"log", {Arg::Text}},
      {"frame_times", {Arg::Text}},
      {"reset_frame_times", {}},
      {"max_samples", {Arg::Count}},
      {"autosave", {}},
      {"recovery", {Arg::Text}},
      {"snapshot", {}},
      {"compare", {Arg::Text, Arg::Text, Arg::Text, Arg::Number}, 3},  // off|split|difference [A B [GAIN]]
      {"divider", {Arg::Number}},
      {"restore_snapshot", {Arg::Count}},
      {"wedge_axis", {Arg::Text, Arg::Text}},
      {"wedge_quality", {Arg::Size, Arg::Count}},
      {"wedge_start", {}},
      {"wait_wedge", {}},
      {"wedge_adopt", {Arg::Count}},
      {"wedge_export_png", {Arg::Text}},
      {"wedge_export_command", {Arg::Text}},
      {"quit", {}},
  };
  return s;
}

bool isCount(const std::string& w) {
  return !w.empty() && w.size() < 10 && std::all_of(w.begin(), w.end(), [](char c) { return c >= '0' && c <= '9'; });
}

bool isNumber(const std::string& w) {
  std::istringstream in(w);
  double x = 0.0;
  char extra = 0;
  return (in >> x) && !(in >> extra) && std::isfinite(x);
}

bool isSize(const std::string& w) {
  const size_t x = w.find('x');
  if (x == std::string::npos || !isCount(w.substr(0, x)) || !isCount(w.substr(x + 1))) return false;
  const int width = std::stoi(w.substr(0, x)), height = std::stoi(w.substr(x + 1));
  return width >= 1 && height >= 1 && width <= 16384 && height <= 16384;
}

const char* expected(Arg a) {
  switch (a) {
    case Arg::Count: return "a whole number >= 0";
    case Arg::Number: return "a number";
    case Arg::Size: return "WxH with W and H in [1, 16384]";
    case Arg::OnOff: return "on or off";
    case Arg::Kind: return "mesh or strand";
    case Arg::Gizmo: return "G, R or S";
    default: return "a value";
  }
}

bool matches(Arg a, const std::string& w) {
  switch (a) {
    case Arg::Count: return isCount(w);
    case Arg::Number: return isNumber(w);
    case Arg::Size: return isSize(w);
    case Arg::OnOff: return w == "on" || w == "off";
    case Arg::Kind: return w == "mesh" || w == "strand";
    case Arg::Gizmo: return w == "G" || w == "R" || w == "S";
    default: return true;
  }
}

}  // namespace

std::vector<ScriptCommand> parseScript(const std::string& text, const std::string& file) {
  std::vector<ScriptCommand> commands;
  std::istringstream in(text);
  std::string raw;
  size_t line = 0;
  while (std::getline(in, raw)) {
    ++line;
    const std::string where = file + ":" + std::to_string(line) + ": ";
    const std::string content = raw.substr(0, raw.find('#'));
    std::istringstream words(content);
    ScriptCommand c{line, {}};
    std::string w;
    while (words >> w) c.words.push_back(w);
    if (c.words.empty()) continue;
    const auto& all = signatures();
    const auto sig = std::find_if(all.begin(), all.end(), [&](const Signature& s) { return c.name() == s.name; });
    if (sig == all.end()) throw GlowError(where + "unknown command \"" + c.name() + "\"");
    // `set` keeps the rest of the line as one JSON value (it may hold spaces).
    if (c.name() == "set" && c.words.size() > 3) {
      const size_t at = content.find(c.words[1]) + c.words[1].size();
      c.words = {"set", c.words[1], content.substr(at)};
    }
    const size_t given = c.words.size() - 1, most = sig->args.size(), least = most - sig->optional;
    if (given < least || given > most)
      throw GlowError(where + "\"" + c.name() + "\" takes " +
                      (least == most ? std::to_string(most) : std::to_string(least) + " to " + std::to_string(most)) +
                      " argument" + (most == 1 ? "" : "s") + ", got " + std::to_string(given));
    for (size_t i = 0; i < given; ++i)
      if (!matches(sig->args[i], c.words[i + 1]))
        throw GlowError(where + "\"" + c.name() + "\" argument " + std::to_string(i + 1) + ": expected " +
                        expected(sig->args[i]) + ", got \"" + c.words[i + 1] + "\"");
    commands.push_back(std::move(c));
  }
  return commands;
}

int scriptCount(const std::string& word) {
  if (!isCount(word)) throw GlowError("expected a whole number >= 0, got \"" + word + "\"");
  return std::stoi(word);
}

double scriptNumber(const std::string& word) {
  if (!isNumber(word)) throw GlowError("expected a number, got \"" + word + "\"");
  return std::stod(word);
}

ScriptSize scriptSize(const std::string& word) {
  if (!isSize(word)) throw GlowError("expected WxH, got \"" + word + "\"");
  const size_t x = word.find('x');
  return {std::stoi(word.substr(0, x)), std::stoi(word.substr(x + 1))};
}

}  // namespace glow::ui
