#include "core/json_reader.h"

#include <charconv>
#include <sstream>
#include <vector>

namespace glow {

std::string formatNumber(double x) {
  if (x == kInfinity) return "inf";
  if (x == -kInfinity) return "-inf";
  // Whole numbers print in full (ranges of counts), the rest in the shortest form that reads back
  // as the same double, so a value just outside a range never prints as the bound itself.
  if (x == std::floor(x) && std::abs(x) < 1e15) return std::to_string(static_cast<long long>(x));
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  return ec == std::errc() ? std::string(buffer, end) : std::to_string(x);
}

namespace {

// A value as an error message shows it: at most 60 bytes, and nested arrays and objects only two
// levels deep ("[[...]]"). Bounded work and stack, however deep or long the value (issue 16: a
// preset of 10^5 nested arrays overflowed the stack of a recursive dump()).
constexpr size_t kDescribeBytes = 60;
constexpr int kDescribeDepth = 2;

void describeInto(const Json& v, int depth, std::string& out) {
  if (out.size() > kDescribeBytes) return;
  if (v.is_array() || v.is_object()) {
    const bool array = v.is_array();
    out += array ? '[' : '{';
    if (!v.empty() && depth >= kDescribeDepth) out += "...";
    else {
      bool first = true;
      for (auto it = v.begin(); it != v.end() && out.size() <= kDescribeBytes; ++it) {
        if (!first) out += ',';
        first = false;
        if (!array) out += toJsonText(Json(it.key())) + ':';
        describeInto(*it, depth + 1, out);
      }
    }
    out += array ? ']' : '}';
    return;
  }
  if (v.is_string()) {
    const std::string& s = v.get_ref<const std::string&>();
    out += toJsonText(Json(s.substr(0, kDescribeBytes + 1)));
    return;
  }
  out += v.dump();  // a number, a boolean or null
}

std::string describeValue(const Json& v) {
  std::string text;
  describeInto(v, 0, text);
  if (text.size() > kDescribeBytes) {
    size_t cut = kDescribeBytes - 3;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 sequence
    text = text.substr(0, cut) + "...";
  }
  return text;
}

}  // namespace

std::string toJsonText(const Json& value, int indent) {
  return value.dump(indent, ' ', false, Json::error_handler_t::replace);
}

std::string Range::describe() const {
  return "[" + formatNumber(lo) + ", " + formatNumber(hi) + "]";
}

void failAt(const JsonSource& src, const std::string& where, const std::string& what) {
  std::string prefix = src.file.empty() ? "" : src.file + ": ";
  throw GlowError(prefix + where + ": " + what);
}

double readNumber(const Json& v, const std::string& where, Range range, const JsonSource& src) {
  if (!v.is_number())
    failAt(src, where, "expected a number in " + range.describe() + ", got " + describeValue(v));
  const double x = v.get<double>();
  if (!std::isfinite(x)) failAt(src, where, "expected a finite number, got " + describeValue(v));
  if (!range.contains(x))
    failAt(src, where, "value " + formatNumber(x) + " is outside the allowed range " + range.describe());
  return x;
}

Vec3 readVec3(const Json& v, const std::string& where, Range range, const JsonSource& src) {
  if (!v.is_array() || v.size() != 3)
    failAt(src, where, "expected an array of 3 numbers, got " + describeValue(v));
  Vec3 out;
  for (int i = 0; i < 3; ++i) out[i] = readNumber(v[i], where + "[" + std::to_string(i) + "]", range, src);
  return out;
}

namespace {

// "file:line:column" of a byte offset, counting as editors do.
std::string positionOf(const std::string& text, size_t offset, const JsonSource& src) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i < std::min(offset, text.size()); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return src.file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

// Finds where a parse failed when the DOM parser cannot say (a number beyond the double range):
// a SAX pass that keeps the JSON path of the value being read and the parser's byte position.
struct FailureLocator : nlohmann::json_sax<Json> {
  struct Level {
    bool array = false;
    size_t index = 0;
    std::string key;
  };
  std::vector<Level> levels;
  std::string path = "$";
  size_t position = 0;

  std::string current() const {
    std::string p = "$";
    for (const Level& l : levels) p += l.array ? "[" + std::to_string(l.index) + "]" : "." + l.key;
    return p;
  }
  void value() {
    if (!levels.empty() && levels.back().array) ++levels.back().index;
  }
  bool null() override { value(); return true; }
  bool boolean(bool) override { value(); return true; }
  bool number_integer(number_integer_t) override { value(); return true; }
  bool number_unsigned(number_unsigned_t) override { value(); return true; }
  bool number_float(number_float_t, const string_t&) override { value(); return true; }
  bool string(string_t&) override { value(); return true; }
  bool binary(binary_t&) override { value(); return true; }
  bool start_object(std::size_t) override { levels.push_back({false, 0, ""}); return true; }
  bool key(string_t& k) override { levels.back().key = k; return true; }
  bool end_object() override { levels.pop_back(); value(); return true; }
  bool start_array(std::size_t) override { levels.push_back({true, 0, ""}); return true; }
  bool end_array() override { levels.pop_back(); value(); return true; }
  bool parse_error(std::size_t at, const std::string&, const nlohmann::detail::exception&) override {
    position = at;
    path = current();
    return false;
  }
};

}  // namespace

Json parseJsonText(const std::string& text, const JsonSource& src) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    // Convert the byte offset nlohmann reports into line:column, the way editors count.
    size_t line = 1, column = 1;
    const size_t end = std::min(text.size(), e.byte > 0 ? static_cast<size_t>(e.byte - 1) : 0);
    for (size_t i = 0; i < end; ++i) {
      if (text[i] == '\n') { ++line; column = 1; } else { ++column; }
    }
    std::string what = e.what();
    const auto pos = what.find("syntax error");
    if (pos != std::string::npos) what = what.substr(pos);
    throw GlowError(src.file + ":" + std::to_string(line) + ":" + std::to_string(column) +
                    ": invalid JSON: " + what);
  } catch (const Json::out_of_range& e) {
    // nlohmann's DOM parser reports a literal beyond the double range (1e400) with neither key
    // nor position; a SAX pass over the same text finds both.
    FailureLocator locator;
    Json::sax_parse(text, &locator);
    const std::string what = e.what();
    throw GlowError(positionOf(text, locator.position > 0 ? locator.position - 1 : 0, src) + ": " + locator.path +
                    ": every number must be finite (" + what.substr(what.find(']') + 2) + ")");
  }
}

ObjectReader::ObjectReader(const Json& value, std::string path, const JsonSource& source)
    : value_(value), path_(std::move(path)), source_(source) {
  if (!value_.is_object()) failAt(source_, path_, "expected an object, got " + describeValue(value_));
}

bool ObjectReader::has(const std::string& key) const { return value_.contains(key); }

void ObjectReader::fail(const std::string& key, const std::string& what) const {
  failAt(source_, key.empty() ? path_ : pathOf(key), what);
}

double ObjectReader::number(const std::string& key, double fallback, Range range) {
  known_.insert(key);
  if (!has(key)) return fallback;
  return readNumber(value_.at(key), pathOf(key), range, source_);
}

int64_t ObjectReader::integer(const std::string& key, int64_t fallback, Range range) {
  known_.insert(key);
  if (!has(key)) return fallback;
  const Json& v = value_.at(key);
  if (!v.is_number_integer())
    fail(key, "expected an integer in " + range.describe() + ", got " + describeValue(v));
  const double x = v.is_number_unsigned() ? static_cast<double>(v.get<uint64_t>())
                                          : static_cast<double>(v.get<int64_t>());
  if (!range.contains(x))
    fail(key, "value " + describeValue(v) + " is outside the allowed range " + range.describe());
  return v.is_number_unsigned() ? static_cast<int64_t>(v.get<uint64_t>()) : v.get<int64_t>();
}

uint64_t ObjectReader::seed(const std::string& key, uint64_t fallback) {
  known_.insert(key);
  if (!has(key)) return fallback;
  const Json& v = value_.at(key);
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<int64_t>() >= 0))
    fail(key, "expected a non-negative integer seed in [0, 2^64-1], got " + describeValue(v));
  return v.get<uint64_t>();
}

bool ObjectReader::boolean(const std::string& key, bool fallback) {
  known_.insert(key);
  if (!has(key)) return fallback;
  const Json& v = value_.at(key);
  if (!v.is_boolean()) fail(key, "expected true or false, got " + describeValue(v));
  return v.get<bool>();
}

std::string ObjectReader::string(const std::string& key, const std::string& fallback) {
  known_.insert(key);
  if (!has(key)) return fallback;
  const Json& v = value_.at(key);
  if (!v.is_string()) fail(key, "expected a string, got " + describeValue(v));
  return v.get<std::string>();
}

std::string ObjectReader::choice(const std::string& key, const std::string& fallback,
                                 const std::vector<std::string>& allowed) {
  const std::string s = string(key, fallback);
  for (const auto& a : allowed)
    if (a == s) return s;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
  fail(key, "\"" + s + "\" is not one of " + list);
}

Vec3 ObjectReader::vec3(const std::string& key, Vec3 fallback, Range range) {
  known_.insert(key);
  if (!has(key)) return fallback;
  return readVec3(value_.at(key), pathOf(key), range, source_);
}

Vec2 ObjectReader::vec2(const std::string& key, Vec2 fallback, Range range) {
  known_.insert(key);
  if (!has(key)) return fallback;
  const Json& v = value_.at(key);
  if (!v.is_array() || v.size() != 2) fail(key, "expected an array of 2 numbers, got " + describeValue(v));
  return Vec2(readNumber(v[0], pathOf(key) + "[0]", range, source_),
              readNumber(v[1], pathOf(key) + "[1]", range, source_));
}

const Json* ObjectReader::optional(const std::string& key) {
  known_.insert(key);
  return has(key) ? &value_.at(key) : nullptr;
}

ObjectReader ObjectReader::object(const std::string& key) {
  static const Json kEmpty = Json::object();
  known_.insert(key);
  return ObjectReader(has(key) ? value_.at(key) : kEmpty, pathOf(key), source_);
}

const Json& ObjectReader::array(const std::string& key) {
  static const Json kEmpty = Json::array();
  known_.insert(key);
  if (!has(key)) return kEmpty;
  const Json& v = value_.at(key);
  if (!v.is_array()) fail(key, "expected an array, got " + describeValue(v));
  return v;
}

void ObjectReader::finish() const {
  for (auto it = value_.begin(); it != value_.end(); ++it) {
    if (known_.count(it.key())) continue;
    std::string list;
    for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
    fail(it.key(), "unknown key; allowed keys here are: " + list);
  }
}

}  // namespace glow
