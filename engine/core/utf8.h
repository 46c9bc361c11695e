#pragma once
// Text that leaves the program as JSON must be valid UTF-8 (RFC 8259), but file names on Linux
// are bytes. Paths and other foreign text are checked here and, for messages, made readable
// without losing a byte: every byte that is not part of a valid UTF-8 sequence becomes "\xNN".
#include <string>
#include <string_view>

namespace glow {

// True when `text` is well-formed UTF-8 (no overlong forms, surrogates or code points > U+10FFFF).
bool isValidUtf8(std::string_view text);

// `text` with each byte outside a well-formed sequence written as the four characters \xNN
// (and a literal backslash left as it is): valid UTF-8, and the bytes stay recoverable.
std::string escapeInvalidUtf8(std::string_view text);

}  // namespace glow
