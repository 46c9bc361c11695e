#include "io/mesh_readers/text_scanner.h"

#include <charconv>
#include <cmath>

#include "core/error.h"
#include "core/utf8.h"

namespace glow {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

}  // namespace

bool TextScanner::nextLine(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  const size_t end = text_.find('\n', pos_);
  const size_t stop = end == std::string_view::npos ? text_.size() : end;
  line = text_.substr(pos_, stop - pos_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  line_ = nextLineNo_++;
  pos_ = end == std::string_view::npos ? text_.size() : end + 1;
  return true;
}

bool TextScanner::nextToken(std::string_view& token) {
  for (;;) {
    while (pos_ < text_.size() && (isSpace(text_[pos_]) || text_[pos_] == '\n')) {
      if (text_[pos_] == '\n') ++nextLineNo_;
      ++pos_;
    }
    if (pos_ >= text_.size()) return false;
    if (comment_ && text_[pos_] == comment_) {
      const size_t end = text_.find('\n', pos_);
      pos_ = end == std::string_view::npos ? text_.size() : end;
      continue;
    }
    const size_t start = pos_;
    while (pos_ < text_.size() && !isSpace(text_[pos_]) && text_[pos_] != '\n' && !(comment_ && text_[pos_] == comment_))
      ++pos_;
    token = text_.substr(start, pos_ - start);
    line_ = nextLineNo_;
    return true;
  }
}

std::string_view TextScanner::requireToken(const char* what) {
  std::string_view token;
  if (!nextToken(token)) {
    line_ = nextLineNo_;
    fail(std::string("unexpected end of file, expected ") + what);
  }
  return token;
}

void TextScanner::fail(const std::string& what) const {
  throw GlowError(escapeInvalidUtf8(name_) + ":" + std::to_string(line_) + ": " + what);
}

bool nextWord(std::string_view& rest, std::string_view& word) {
  size_t i = 0;
  while (i < rest.size() && isSpace(rest[i])) ++i;
  if (i == rest.size()) {
    rest = {};
    return false;
  }
  size_t j = i;
  while (j < rest.size() && !isSpace(rest[j])) ++j;
  word = rest.substr(i, j - i);
  rest.remove_prefix(j);
  return true;
}

std::string quoted(std::string_view token) {
  constexpr size_t kMax = 40;
  const bool cut = token.size() > kMax;
  return "\"" + escapeInvalidUtf8(token.substr(0, kMax)) + (cut ? "...\"" : "\"");
}

double parseFiniteNumber(std::string_view token, const TextScanner& at) {
  double x = 0.0;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, x);
  if (ec == std::errc::result_out_of_range) at.fail("number " + quoted(token) + " is out of the range of a double");
  if (ec != std::errc() || ptr != end) at.fail("expected a number, got " + quoted(token));
  if (!std::isfinite(x)) at.fail("number " + quoted(token) + " is not finite");
  return x;
}

int64_t parseInteger(std::string_view token, int64_t lo, int64_t hi, const char* what, const TextScanner& at) {
  int64_t x = 0;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, x);
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (ec != std::errc() && ec != std::errc::result_out_of_range)
    at.fail(std::string("expected a whole number (") + what + "), got " + quoted(token));
  if (ptr != end) at.fail(std::string("expected a whole number (") + what + "), got " + quoted(token));
  if (ec == std::errc::result_out_of_range || x < lo || x > hi)
    at.fail(std::string(what) + " " + quoted(token) + " is outside " + range);
  return x;
}

}  // namespace glow
