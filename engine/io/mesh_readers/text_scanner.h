#pragma once
// Lines and whitespace-separated tokens of a text mesh format (OBJ, OFF, ASCII PLY, ASCII STL),
// read in place from the file's bytes, with the line number every message starts with
// ("name:line: what"). Numbers are parsed strictly: "inf", "nan", "1e309", "1,5" and "0x1p3" are
// errors, never a stream that silently failed.
#include <cstdint>
#include <string>
#include <string_view>

namespace glow {

class TextScanner {
 public:
  // `comment`: a character that starts a comment running to the end of the line (0: none);
  // `firstLine`: the line number of the text's first line (text that follows a header).
  TextScanner(std::string_view text, const std::string& name, char comment = 0, size_t firstLine = 1)
      : text_(text), name_(name), comment_(comment), nextLineNo_(firstLine) {}

  // The next line without its line break; false at the end of the text.
  bool nextLine(std::string_view& line);
  // The next token, across line breaks (and past comments); false at the end of the text.
  bool nextToken(std::string_view& token);
  // nextToken() or fail("unexpected end of file, expected <what>").
  std::string_view requireToken(const char* what);

  size_t line() const { return line_; }
  size_t offset() const { return pos_; }  // bytes consumed
  const std::string& name() const { return name_; }
  [[noreturn]] void fail(const std::string& what) const;

 private:
  std::string_view text_;
  std::string name_;
  char comment_;
  size_t pos_ = 0;
  size_t line_ = 0;        // of the last line or token returned
  size_t nextLineNo_;      // of the text at pos_
};

// Splits a line into whitespace-separated words, one at a time: `while (nextWord(line, w))`.
bool nextWord(std::string_view& rest, std::string_view& word);

// A token for a message: quoted, at most 40 bytes, non-UTF-8 bytes escaped.
std::string quoted(std::string_view token);

double parseFiniteNumber(std::string_view token, const TextScanner& at);
// A whole number in [lo, hi]; `what` names it in the message ("vertex count").
int64_t parseInteger(std::string_view token, int64_t lo, int64_t hi, const char* what, const TextScanner& at);

}  // namespace glow
