#pragma once
// Strict reading of JSON presets (DESIGN.md "Files"). Every value is read through an
// ObjectReader that knows its JSON path, so an unknown key, a wrong type, NaN/Inf or an
// out-of-range value becomes a GlowError naming the file, the path and the allowed range.
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/field_range.h"
#include "core/math.h"

namespace glow {

using Json = nlohmann::json;


// The context every error message starts with: the file being read.
struct JsonSource {
  std::string file;  // shown first in every error; may be empty for in-memory JSON
};

class ObjectReader {
 public:
  // `value` must be an object, otherwise a GlowError names `path`.
  ObjectReader(const Json& value, std::string path, const JsonSource& source);

  bool has(const std::string& key) const;
  const std::string& path() const { return path_; }
  std::string pathOf(const std::string& key) const { return path_ + "." + key; }

  // Each read marks the key as known. Absent keys give the default.
  double number(const std::string& key, double fallback, Range range);
  int64_t integer(const std::string& key, int64_t fallback, Range range);
  uint64_t seed(const std::string& key, uint64_t fallback);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  // A string that must be one of `allowed`.
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed);
  Vec3 vec3(const std::string& key, Vec3 fallback, Range range);
  Vec2 vec2(const std::string& key, Vec2 fallback, Range range);

  // Nested values: `key` is marked known; the caller reads them. Absent -> nullptr.
  const Json* optional(const std::string& key);
  ObjectReader object(const std::string& key);  // absent -> reader of an empty object
  const Json& array(const std::string& key);    // absent -> empty array
  void markKnown(const std::string& key) { known_.insert(key); }

  // Throws when the object holds a key nobody read, listing the keys that are allowed.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  const JsonSource& source() const { return source_; }

 private:
  const Json& value_;
  std::string path_;
  const JsonSource& source_;
  std::set<std::string> known_;
};

// Checks that a JSON value is a finite number in `range`; `where` is its full path.
double readNumber(const Json& v, const std::string& where, Range range, const JsonSource& src);
Vec3 readVec3(const Json& v, const std::string& where, Range range, const JsonSource& src);
[[noreturn]] void failAt(const JsonSource& src, const std::string& where, const std::string& what);

// Parses text, turning a syntax error's byte offset into "file:line:column".
Json parseJsonText(const std::string& text, const JsonSource& src);

// JSON text for output. Every JSON output goes through here: a string that is not valid UTF-8
// (a file name is bytes) has its bad bytes replaced by U+FFFD instead of making dump() throw.
// Paths meant to be read back are checked before they get here (savePreset).
std::string toJsonText(const Json& value, int indent = -1);

inline Json toJson(const Vec3& v) { return Json::array({v.x, v.y, v.z}); }
inline Json toJson(const Vec2& v) { return Json::array({v.x, v.y}); }

}  // namespace glow
