#pragma once
// Settings structs list their fields once, in `visitFields(v)`, calling
//   v(key, number_field, Range, doc)   for double, int64_t, Vec2, Vec3
//   v(key, field, doc)                 for bool, std::string and uint64_t seeds
//   v(key, enum_field, Choices, doc)   for enumerations
//   v(key, nested, doc)                for a nested settings struct (its own JSON object)
// `doc` starts with the unit ("world units: ...") where there is one. FieldReader, FieldWriter and
// FieldDocumenter turn that list into strict reading, complete writing and the preset reference,
// so the key, range, default and meaning of a setting are written down in exactly one place.
#include <utility>
#include <vector>

#include "core/json_reader.h"

namespace glow {

template <class T>
concept HasFields = requires(T& t, int& visitor) { t.visitFields(visitor); };

template <class E>
struct Choices {
  std::vector<std::pair<const char*, E>> names;
  const char* nameOf(E e) const {
    for (const auto& [n, v] : names)
      if (v == e) return n;
    return names.front().first;
  }
};

struct FieldReader {
  ObjectReader& r;
  void operator()(const char* k, double& f, Range range, const char*) { f = r.number(k, f, range); }
  void operator()(const char* k, int64_t& f, Range range, const char*) { f = r.integer(k, f, range); }
  void operator()(const char* k, Vec3& f, Range range, const char*) { f = r.vec3(k, f, range); }
  void operator()(const char* k, Vec2& f, Range range, const char*) { f = r.vec2(k, f, range); }
  void operator()(const char* k, bool& f, const char*) { f = r.boolean(k, f); }
  void operator()(const char* k, std::string& f, const char*) { f = r.string(k, f); }
  void operator()(const char* k, uint64_t& f, const char*) { f = r.seed(k, f); }
  template <class T>
    requires HasFields<T>
  void operator()(const char* k, T& f, const char*) {
    ObjectReader sub = r.object(k);
    FieldReader nested{sub};
    f.visitFields(nested);
    sub.finish();
  }
  template <class E>
  void operator()(const char* k, E& f, const Choices<E>& c, const char*) {
    std::vector<std::string> allowed;
    for (const auto& [n, v] : c.names) allowed.push_back(n);
    const std::string name = r.choice(k, c.nameOf(f), allowed);
    for (const auto& [n, v] : c.names)
      if (name == n) f = v;
  }
};

struct FieldWriter {
  Json& j;
  void operator()(const char* k, const double& f, Range, const char*) { j[k] = f; }
  void operator()(const char* k, const int64_t& f, Range, const char*) { j[k] = f; }
  void operator()(const char* k, const Vec3& f, Range, const char*) { j[k] = toJson(f); }
  void operator()(const char* k, const Vec2& f, Range, const char*) { j[k] = toJson(f); }
  void operator()(const char* k, const bool& f, const char*) { j[k] = f; }
  void operator()(const char* k, const std::string& f, const char*) { j[k] = f; }
  void operator()(const char* k, const uint64_t& f, const char*) { j[k] = f; }
  template <class E>
  void operator()(const char* k, const E& f, const Choices<E>& c, const char*) { j[k] = c.nameOf(f); }
  template <class T>
    requires HasFields<T>
  void operator()(const char* k, const T& f, const char*) {
    Json sub = Json::object();
    T copy = f;
    FieldWriter nested{sub};
    copy.visitFields(nested);
    j[k] = sub;
  }
};

// One row of the preset reference: what FieldDocumenter collects.
struct FieldDoc {
  std::string key, type, range, fallback, doc;
};

// Describes every field with its current value as the default (run it on a default object).
struct FieldDocumenter {
  std::vector<FieldDoc>& rows;
  static std::string number(double x) { return Json(x).dump(); }
  void operator()(const char* k, const double& f, Range r, const char* d) { rows.push_back({k, "number", r.describe(), number(f), d}); }
  void operator()(const char* k, const int64_t& f, Range r, const char* d) { rows.push_back({k, "integer", r.describe(), std::to_string(f), d}); }
  void operator()(const char* k, const Vec3& f, Range r, const char* d) { rows.push_back({k, "[x, y, z]", "each in " + r.describe(), toJson(f).dump(), d}); }
  void operator()(const char* k, const Vec2& f, Range r, const char* d) { rows.push_back({k, "[x, y]", "each in " + r.describe(), toJson(f).dump(), d}); }
  void operator()(const char* k, const bool& f, const char* d) { rows.push_back({k, "boolean", "true, false", f ? "true" : "false", d}); }
  void operator()(const char* k, const std::string& f, const char* d) { rows.push_back({k, "string", "", Json(f).dump(), d}); }
  void operator()(const char* k, const uint64_t& f, const char* d) { rows.push_back({k, "integer", "[0, 2^64-1]", std::to_string(f), d}); }
  template <class T>
    requires HasFields<T>
  void operator()(const char* k, const T& f, const char*) {
    T copy = f;
    std::vector<FieldDoc> nested;
    FieldDocumenter inner{nested};
    copy.visitFields(inner);
    for (FieldDoc& row : nested) {
      row.key = std::string(k) + "." + row.key;
      rows.push_back(row);
    }
  }
  template <class E>
  void operator()(const char* k, const E& f, const Choices<E>& c, const char* d) {
    std::string names;
    for (const auto& [n, v] : c.names) names += (names.empty() ? "" : ", ") + std::string("\"") + n + "\"";
    rows.push_back({k, "string", names, std::string("\"") + c.nameOf(f) + "\"", d});
  }
};

template <class T>
std::vector<FieldDoc> documentFields(const T& value) {
  std::vector<FieldDoc> rows;
  T copy = value;
  FieldDocumenter visitor{rows};
  copy.visitFields(visitor);
  return rows;
}

// Reads every field of `value` from `reader` (absent keys keep their current value).
template <class T>
void readFields(ObjectReader& reader, T& value) {
  FieldReader visitor{reader};
  value.visitFields(visitor);
}

// Writes every field of `value` into `out`.
template <class T>
void writeFields(const T& value, Json& out) {
  T copy = value;
  FieldWriter visitor{out};
  copy.visitFields(visitor);
}

}  // namespace glow
