#pragma once
// Settings structs list their fields once, in `visitFields(v)`, calling
//   v(key, number_field, Range)   for double, int64_t, Vec2, Vec3
//   v(key, field)                 for bool, std::string and uint64_t seeds
//   v(key, enum_field, Choices)   for enumerations
// FieldReader and FieldWriter below turn that list into strict preset reading and complete
// writing, so the keys, ranges and defaults of a setting are written down in exactly one place.
#include <utility>
#include <vector>

#include "io/json_reader.h"

namespace glow {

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
  void operator()(const char* k, double& f, Range range) { f = r.number(k, f, range); }
  void operator()(const char* k, int64_t& f, Range range) { f = r.integer(k, f, range); }
  void operator()(const char* k, Vec3& f, Range range) { f = r.vec3(k, f, range); }
  void operator()(const char* k, Vec2& f, Range range) { f = r.vec2(k, f, range); }
  void operator()(const char* k, bool& f) { f = r.boolean(k, f); }
  void operator()(const char* k, std::string& f) { f = r.string(k, f); }
  void operator()(const char* k, uint64_t& f) { f = r.seed(k, f); }
  template <class E>
  void operator()(const char* k, E& f, const Choices<E>& c) {
    std::vector<std::string> allowed;
    for (const auto& [n, v] : c.names) allowed.push_back(n);
    const std::string name = r.choice(k, c.nameOf(f), allowed);
    for (const auto& [n, v] : c.names)
      if (name == n) f = v;
  }
};

struct FieldWriter {
  Json& j;
  void operator()(const char* k, const double& f, Range) { j[k] = f; }
  void operator()(const char* k, const int64_t& f, Range) { j[k] = f; }
  void operator()(const char* k, const Vec3& f, Range) { j[k] = toJson(f); }
  void operator()(const char* k, const Vec2& f, Range) { j[k] = toJson(f); }
  void operator()(const char* k, const bool& f) { j[k] = f; }
  void operator()(const char* k, const std::string& f) { j[k] = f; }
  void operator()(const char* k, const uint64_t& f) { j[k] = f; }
  template <class E>
  void operator()(const char* k, const E& f, const Choices<E>& c) { j[k] = c.nameOf(f); }
};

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
