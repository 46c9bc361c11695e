#pragma once
// Command-line values CLI11 cannot check on its own: "WxH" (glow render --resolution,
// glow-editor --size) and seeds. Each is a validator, so a malformed or out-of-range value is a
// parse error naming the option (exit code 2, docs/cli.md), never an exception from std::stoi or
// a negative seed wrapped round to 2^64 - 1.
#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

namespace glow::app {

struct Size2 {
  int width = 0, height = 0;
};

// W and H whole numbers in [lo, hi], separated by 'x' or 'X', nothing else.
inline std::optional<Size2> parseSize(const std::string& text, int lo, int hi) {
  const size_t x = text.find_first_of("xX");
  if (x == std::string::npos) return std::nullopt;
  auto number = [&](size_t from, size_t to) -> std::optional<int> {
    int v = 0;
    const char* end = text.data() + to;
    const auto [ptr, ec] = std::from_chars(text.data() + from, end, v);
    if (from == to || ec != std::errc() || ptr != end || v < lo || v > hi) return std::nullopt;
    return v;
  };
  const auto w = number(0, x), h = number(x + 1, text.size());
  if (!w || !h) return std::nullopt;
  return Size2{*w, *h};
}

inline CLI::Validator sizeValidator(int lo, int hi) {
  const std::string range = "W and H whole numbers in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        return parseSize(text, lo, hi) ? std::string() : "expected WxH with " + range + ", got \"" + text + "\"";
      },
      "WxH");
}

// A seed: a whole number in [0, 2^64 - 1], digits only (CLI11 would take "-1" as 2^64 - 1).
inline CLI::Validator seedValidator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        uint64_t v = 0;
        const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (text.empty() || ec != std::errc() || ptr != text.data() + text.size())
          return "expected a whole number in [0, 2^64-1], got \"" + text + "\"";
        return std::string();
      },
      "SEED");
}

}  // namespace glow::app
