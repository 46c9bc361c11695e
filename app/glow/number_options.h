#pragma once
// Numbers on the command line are read as numbers ("1e3" is 1000 wherever a count is asked for)
// and their ranges print as preset errors print them (formatNumber: shortest round-trip form), so
// `--tolerance` says "[1e-12, 0.1]", not "0.000000 to 0.100000". One helper for every subcommand.
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

#include "core/field_range.h"

namespace glow::cli {

// The whole text as a finite double, or nothing.
inline bool parseNumber(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno == 0 && std::isfinite(out);
}

// A whole number in [lo, hi]; written in any numeric form, handed on as digits.
inline CLI::Validator countIn(double lo, double hi) {
  const std::string range = Range{lo, hi}.describe();
  CLI::Validator v(
      [lo, hi, range](std::string& text) -> std::string {
        double x = 0.0;
        if (!parseNumber(text, x) || x != std::floor(x) || x < lo || x > hi)
          return "expected a whole number in " + range + ", got \"" + text + "\"";
        text = std::to_string(static_cast<long long>(x));
        return "";
      },
      "INT in " + range);
  return v;
}

// A number in [lo, hi] (open at zero when lo is 0 and `positive`).
inline CLI::Validator numberIn(double lo, double hi, bool positive = false) {
  const std::string range = positive ? "(0, " + formatNumber(hi) + "]" : Range{lo, hi}.describe();
  CLI::Validator v(
      [lo, hi, positive, range](std::string& text) -> std::string {
        double x = 0.0;
        if (!parseNumber(text, x)) return "expected a number in " + range + ", got \"" + text + "\"";
        if (x < lo || x > hi || (positive && !(x > 0.0)))
          return "value " + formatNumber(x) + " is outside the allowed range " + range;
        return "";
      },
      "NUMBER in " + range);
  return v;
}

}  // namespace glow::cli
