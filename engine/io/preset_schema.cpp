#include "io/preset_schema.h"

#include <limits>

#include "core/field_visitors.h"
#include "discharge/gas.h"
#include "io/preset.h"
#include "scene/scene.h"

namespace glow {

namespace {

// A number's bounds; infinite ends are left open.
void bounds(Json& s, Range r) {
  if (std::isfinite(r.lo)) s["minimum"] = r.lo;
  if (std::isfinite(r.hi)) s["maximum"] = r.hi;
}

Json vectorSchema(size_t n, Range r, Json fallback, const char* doc) {
  Json item{{"type", "number"}};
  bounds(item, r);
  return Json{{"type", "array"}, {"items", item}, {"minItems", n}, {"maxItems", n}, {"default", fallback},
              {"description", doc}};
}

// One visitFields list as the "properties" of an object schema, defaults from the current values.
struct FieldSchema {
  Json& properties;
  void operator()(const char* k, const double& f, Range r, const char* d) {
    Json s{{"type", "number"}, {"default", f}, {"description", d}};
    bounds(s, r);
    properties[k] = s;
  }
  void operator()(const char* k, const int64_t& f, Range r, const char* d) {
    Json s{{"type", "integer"}, {"default", f}, {"description", d}};
    bounds(s, r);
    properties[k] = s;
  }
  void operator()(const char* k, const Vec3& f, Range r, const char* d) { properties[k] = vectorSchema(3, r, toJson(f), d); }
  void operator()(const char* k, const Vec2& f, Range r, const char* d) { properties[k] = vectorSchema(2, r, toJson(f), d); }
  void operator()(const char* k, const bool& f, const char* d) {
    properties[k] = Json{{"type", "boolean"}, {"default", f}, {"description", d}};
  }
  void operator()(const char* k, const std::string& f, const char* d) {
    properties[k] = Json{{"type", "string"}, {"default", f}, {"description", d}};
  }
  void operator()(const char* k, const uint64_t& f, const char* d) {
    properties[k] = Json{{"type", "integer"}, {"minimum", 0}, {"maximum", std::numeric_limits<uint64_t>::max()},
                         {"default", f}, {"description", d}};
  }
  template <class T>
    requires HasFields<T>
  void operator()(const char* k, const T& f, const char* d) {
    Json nested = objectOf(f);
    nested["description"] = d;
    properties[k] = nested;
  }
  template <class E>
  void operator()(const char* k, const E& f, const Choices<E>& c, const char* d) {
    Json names = Json::array();
    for (const auto& [n, v] : c.names) names.push_back(n);
    properties[k] = Json{{"type", "string"}, {"enum", names}, {"default", c.nameOf(f)}, {"description", d}};
  }

  template <class T>
  static Json objectOf(const T& value) {
    Json props = Json::object();
    T copy = value;
    FieldSchema visitor{props};
    copy.visitFields(visitor);
    return Json{{"type", "object"}, {"properties", props}, {"additionalProperties", false}};
  }
};

Json vec3Array() {
  Json item{{"type", "number"}, {"minimum", -1e6}, {"maximum", 1e6}};
  return Json{{"type", "array"}, {"items", item}, {"minItems", 3}, {"maxItems", 3}};
}

// Each kind of a tagged variant: its fields plus the tag `tagKey: kName`; `optionalTag` names the
// kind the reader takes when the tag is absent.
template <class Variant, size_t... I>
Json tagged(const std::string& tagKey, const char* optionalTag, std::index_sequence<I...>) {
  Json kinds = Json::array();
  auto one = [&](auto kind) {
    Json s = FieldSchema::objectOf(kind);
    s["properties"][tagKey] = Json{{"const", decltype(kind)::kName}};
    if (!optionalTag || std::string(optionalTag) != decltype(kind)::kName) s["required"] = Json::array({tagKey});
    kinds.push_back(s);
  };
  (one(std::variant_alternative_t<I, Variant>{}), ...);
  return Json{{"oneOf", kinds}};
}

template <class Variant>
Json tagged(const std::string& tagKey, const char* optionalTag) {
  return tagged<Variant>(tagKey, optionalTag, std::make_index_sequence<std::variant_size_v<Variant>>{});
}

Json dischargeSchema() {
  Json s = FieldSchema::objectOf(DischargeSettings{});
  Json gases = Json::array();
  for (const Gas& g : GasLibrary::builtin().gases()) gases.push_back(g.name);
  s["properties"]["gas"]["enum"] = gases;
  s["properties"]["ion_density_profile"] = Json{
      {"type", "array"},
      {"description", "P(s) = ion_density * factor(s / L), piecewise linear, u strictly increasing; empty: constant"},
      {"items",
       {{"type", "array"},
        {"prefixItems", Json::array({Json{{"type", "number"}, {"minimum", 0}, {"maximum", 1}},
                                     Json{{"type", "number"}, {"minimum", 0}, {"maximum", 1e6}}})},
        {"minItems", 2},
        {"maxItems", 2}}}};
  s["properties"]["colour"] = Json{
      {"description", "linear sRGB of the glow instead of the gas's, used with its largest component 1; null: the gas's"},
      {"oneOf", Json::array({Json{{"type", "null"}},
                             Json{{"type", "array"},
                                  {"items", {{"type", "number"}, {"minimum", 0}, {"maximum", kColourComponentMax}}},
                                  {"minItems", 3},
                                  {"maxItems", 3}}})}};
  return s;
}

Json materialSchema() {
  Json s = tagged<Material>("type", DiffuseMaterial::kName);
  for (Json& kind : s["oneOf"])
    if (kind["properties"]["type"]["const"] == ConductorMaterial::kName) kind["properties"]["metal"]["enum"] = metalNames();
  return s;
}

}  // namespace

Json presetJsonSchema() {
  const Json discharge = dischargeSchema();
  Json source = tagged<ProceduralMesh>("procedural", nullptr);
  source["oneOf"].push_back(Json{{"type", "object"},
                                 {"properties", {{"file", {{"type", "string"}, {"minLength", 1}}}}},
                                 {"required", Json::array({"file"})},
                                 {"additionalProperties", false}});
  source["description"] = "{\"file\": PATH} (relative to the preset) or {\"procedural\": KIND, ...}";
  const Json mesh{{"type", "object"},
                  {"properties",
                   {{"name", {{"type", "string"}, {"default", "mesh"}}},
                    {"source", source},
                    {"transform", FieldSchema::objectOf(Transform{})},
                    {"material", materialSchema()},
                    {"strands", FieldSchema::objectOf(StrandSettings{})},
                    {"discharge", discharge}}},
                  {"required", Json::array({"source"})},
                  {"additionalProperties", false}};
  const Json strand{{"type", "object"},
                    {"properties",
                     {{"points", {{"type", "array"}, {"items", vec3Array()}, {"minItems", 4}, {"maxItems", 4}}},
                      {"discharge", discharge}}},
                    {"required", Json::array({"points"})},
                    {"additionalProperties", false}};
  return Json{
      {"$schema", "https://json-schema.org/draft/2020-12/schema"},
      {"$id", kPresetSchemaId},
      {"title", "glow preset, version " + std::to_string(kPresetVersion)},
      {"description", "A Glow scene (docs/preset.md). Generated by `glow preset-schema` from the reader's field lists."},
      {"type", "object"},
      {"properties",
       {{"$schema", {{"type", "string"}, {"description", "the schema this file follows (ignored by glow)"}}},
        {"format", {{"const", kPresetFormat}}},
        {"version", {{"const", kPresetVersion}}},
        {"camera", FieldSchema::objectOf(CameraSettings{})},
        {"environment", FieldSchema::objectOf(EnvironmentSettings{})},
        {"render", FieldSchema::objectOf(RenderSettings{})},
        {"discharge", discharge},
        {"meshes", {{"type", "array"}, {"items", mesh}}},
        {"strands", {{"type", "array"}, {"items", strand}}}}},
      {"required", Json::array({"format", "version"})},
      {"additionalProperties", false}};
}

}  // namespace glow
