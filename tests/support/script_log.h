#pragma once
// The JSON lines the editor's scripted mode prints (`log LABEL`, ui/script/script_runner.h), in
// order, from the whole output of a run; every other line is skipped.
#include <nlohmann/json.hpp>

#include <sstream>
#include <string>
#include <vector>

namespace glow::test {

inline std::vector<nlohmann::json> logLines(const std::string& output) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] == '{') lines.push_back(nlohmann::json::parse(line));
  return lines;
}

}  // namespace glow::test
