#include "io/preset.h"

#include <filesystem>

#include "core/field_visitors.h"
#include "core/utf8.h"
#include "io/atomic_file.h"
#include "io/discharge_preset.h"
#include "io/file_access.h"
#include "io/mesh_file.h"

namespace glow {

namespace fs = std::filesystem;

namespace {

// ---- variants by name: one table drives both reading and writing --------------------------

template <class Variant, size_t... I>
bool readVariantByName(const std::string& name, ObjectReader& r, Variant& out, std::index_sequence<I...>) {
  bool found = false;
  auto tryKind = [&](auto kind) {
    if (found || name != decltype(kind)::kName) return;
    readFields(r, kind);
    out = kind;
    found = true;
  };
  (tryKind(std::variant_alternative_t<I, Variant>{}), ...);
  return found;
}

template <class Variant, size_t... I>
std::vector<std::string> variantNames(std::index_sequence<I...>) {
  return {std::variant_alternative_t<I, Variant>::kName...};
}

// Reads `{ tagKey: "<kind>", ...fields of that kind }` into one alternative of Variant.
template <class Variant>
Variant readTaggedVariant(ObjectReader& r, const std::string& tagKey, const std::string& fallbackTag) {
  constexpr auto seq = std::make_index_sequence<std::variant_size_v<Variant>>{};
  const std::string tag = r.choice(tagKey, fallbackTag, variantNames<Variant>(seq));
  Variant out;
  readVariantByName(tag, r, out, seq);
  r.finish();
  return out;
}

template <class Variant>
Json writeTaggedVariant(const Variant& v, const std::string& tagKey) {
  return std::visit(
      [&](const auto& kind) {
        Json j = Json::object();
        j[tagKey] = std::decay_t<decltype(kind)>::kName;
        writeFields(kind, j);
        return j;
      },
      v);
}

// ---- sections ------------------------------------------------------------------------------

template <class T>
T readSection(ObjectReader& parent, const std::string& key, T value) {
  ObjectReader r = parent.object(key);
  readFields(r, value);
  r.finish();
  return value;
}

MeshSource readMeshSource(ObjectReader& parent) {
  ObjectReader r = parent.object("source");
  if (r.has("file")) {
    MeshFile file{r.string("file", "")};
    if (file.path.empty()) r.fail("file", "the mesh path is empty");
    r.finish();
    return file;
  }
  if (!r.has("procedural")) r.fail("", "a mesh source needs \"file\": PATH or \"procedural\": KIND");
  return readTaggedVariant<ProceduralMesh>(r, "procedural", "cube");
}

Json writeMeshSource(const MeshSource& source) {
  if (const auto* file = std::get_if<MeshFile>(&source)) return Json{{"file", file->path}};
  return writeTaggedVariant(std::get<ProceduralMesh>(source), "procedural");
}

Material readMaterial(ObjectReader& parent) {
  ObjectReader r = parent.object("material");
  Material m = readTaggedVariant<Material>(r, "type", DiffuseMaterial::kName);
  if (const auto* c = std::get_if<ConductorMaterial>(&m)) {
    const auto& names = metalNames();
    if (std::find(names.begin(), names.end(), c->metal) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      r.fail("metal", "\"" + c->metal + "\" is not a known metal (" + list + ")");
    }
  }
  return m;
}

// A discharge override is validated against the scene's settings now, and kept as the keys it sets.
DischargeOverride readOverrideOf(ObjectReader& parent, const DischargeSettings& sceneDischarge) {
  const Json* value = parent.optional("discharge");
  if (!value) return {};
  ObjectReader r(*value, parent.pathOf("discharge"), parent.source());
  return readDischargeOverride(r, sceneDischarge);
}

Transform readTransform(ObjectReader& parent) {
  Transform t = readSection(parent, "transform", Transform{});
  for (int i = 0; i < 3; ++i)
    if (t.scale[i] == 0.0)
      failAt(parent.source(), parent.pathOf("transform") + ".scale[" + std::to_string(i) + "]",
             "a scale of 0 collapses the mesh; allowed: any non-zero value in [-1e+06, 1e+06]");
  return t;
}

SceneMesh readMesh(const Json& value, const std::string& path, const JsonSource& src, const Scene& scene) {
  ObjectReader r(value, path, src);
  SceneMesh mesh;
  mesh.name = r.string("name", "mesh");
  mesh.source = readMeshSource(r);
  mesh.transform = readTransform(r);
  mesh.material = readMaterial(r);
  mesh.strands = readSection(r, "strands", StrandSettings{});
  mesh.discharge_override = readOverrideOf(r, scene.discharge);
  r.finish();
  return mesh;
}

ExplicitStrand readExplicitStrand(const Json& value, const std::string& path, const JsonSource& src,
                                  const Scene& scene) {
  ObjectReader r(value, path, src);
  ExplicitStrand strand;
  const Json& points = r.array("points");
  if (points.size() != 4)
    r.fail("points", "expected the 4 control points of a cubic Bezier, got " + std::to_string(points.size()));
  for (int i = 0; i < 4; ++i)
    strand.curve.p[i] = readVec3(points[i], r.pathOf("points") + "[" + std::to_string(i) + "]", Range{-1e6, 1e6}, src);
  if (glm::length(strand.curve.p[3] - strand.curve.p[0]) == 0.0 && strand.curve.p[1] == strand.curve.p[0] &&
      strand.curve.p[2] == strand.curve.p[0])
    r.fail("points", "all four control points coincide: the strand has no length");
  strand.discharge_override = readOverrideOf(r, scene.discharge);
  r.finish();
  return strand;
}

}  // namespace

Scene parsePreset(const std::string& text, const std::string& file, const std::string& baseDir) {
  const JsonSource src{file};
  const Json root = parseJsonText(text, src);
  ObjectReader r(root, "$", src);
  r.string("$schema", "");  // names the JSON Schema for editors (io/preset_schema.h); glow ignores it
  const std::string format = r.string("format", "");
  if (format != kPresetFormat) r.fail("format", "expected \"" + std::string(kPresetFormat) + "\", got \"" + format + "\"");
  const int64_t version = r.integer("version", 0, Range{1, 1e9});
  if (version != kPresetVersion)
    r.fail("version", "this build reads version " + std::to_string(kPresetVersion) + ", the file is version " +
                          std::to_string(version));

  Scene scene;
  scene.base_dir = baseDir;
  scene.camera = readSection(r, "camera", CameraSettings{});
  if (glm::length(scene.camera.target - scene.camera.position) == 0.0)
    r.fail("camera", "position and target coincide: the camera has no view direction");
  {
    ObjectReader d = r.object("discharge");
    scene.discharge = readDischarge(d, DischargeSettings{});
  }
  scene.environment = readSection(r, "environment", EnvironmentSettings{});
  scene.render = readSection(r, "render", RenderSettings{});

  const Json& meshes = r.array("meshes");
  for (size_t i = 0; i < meshes.size(); ++i)
    scene.meshes.push_back(readMesh(meshes[i], "$.meshes[" + std::to_string(i) + "]", src, scene));
  const Json& strands = r.array("strands");
  for (size_t i = 0; i < strands.size(); ++i)
    scene.strands.push_back(readExplicitStrand(strands[i], "$.strands[" + std::to_string(i) + "]", src, scene));
  r.finish();
  return scene;
}

Scene readPresetFile(const std::string& path) {
  const std::string text = readRegularFile(path, kMaxPresetBytes, "preset");
  const fs::path parent = fs::path(path).parent_path();
  return parsePreset(text, path, parent.empty() ? "." : parent.string());
}

template <class T>
Json sectionJson(const T& value) {
  Json j = Json::object();
  writeFields(value, j);
  return j;
}

Json presetToJson(const Scene& scene) {
  Json root = Json::object();
  root["format"] = kPresetFormat;
  root["version"] = kPresetVersion;
  root["camera"] = sectionJson(scene.camera);
  root["environment"] = sectionJson(scene.environment);
  root["render"] = sectionJson(scene.render);
  root["discharge"] = writeDischarge(scene.discharge);
  Json meshes = Json::array();
  for (const SceneMesh& m : scene.meshes) {
    Json j = Json::object();
    j["name"] = m.name;
    j["source"] = writeMeshSource(m.source);
    j["transform"] = sectionJson(m.transform);
    j["material"] = writeTaggedVariant(m.material, "type");
    j["strands"] = sectionJson(m.strands);
    if (!m.discharge_override.empty()) j["discharge"] = writeDischargeOverride(m.discharge_override);
    meshes.push_back(j);
  }
  root["meshes"] = meshes;
  Json strands = Json::array();
  for (const ExplicitStrand& s : scene.strands) {
    Json j = Json::object();
    Json points = Json::array();
    for (const Vec3& p : s.curve.p) points.push_back(toJson(p));
    j["points"] = points;
    if (!s.discharge_override.empty()) j["discharge"] = writeDischargeOverride(s.discharge_override);
    strands.push_back(j);
  }
  root["strands"] = strands;
  return root;
}

std::string presetToText(const Scene& scene) { return toJsonText(presetToJson(scene), 2) + "\n"; }

std::string resolvePresetPath(const Scene& scene, const std::string& path) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(scene.base_dir) / path).lexically_normal().string();
}

namespace {

// `path` made absolute and with its links resolved as far as they exist (a path that cannot be
// resolved, a loop, is a GlowError naming it).
fs::path resolved(const fs::path& path) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec);
  const fs::path out = ec ? fs::path() : fs::weakly_canonical(absolute, ec);
  if (ec) failPath(path.string(), ec.message());
  return out;
}

// A path written relative to `fromDir`, rewritten relative to `toDir` (absolute stays absolute).
std::string rebasePath(const std::string& path, const std::string& fromDir, const std::string& toDir) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return resolved(fs::path(fromDir) / path).lexically_relative(resolved(toDir)).string();
}

// A preset is UTF-8 text: a file name that is not (Linux names are bytes) cannot be written into
// one and read back as the same name.
void requireUtf8Path(const std::string& path, const std::string& where) {
  if (!isValidUtf8(path))
    throw GlowError(where + ": the path " + displayPath(path) +
                    " is not valid UTF-8, so a preset cannot store it; rename the file");
}

}  // namespace

Scene savePreset(const Scene& scene, const std::string& path) {
  Scene saved = scene;
  const fs::path parent = fs::path(path).parent_path();
  saved.base_dir = parent.empty() ? "." : parent.string();
  if (resolved(saved.base_dir) != resolved(scene.base_dir)) {
    for (SceneMesh& m : saved.meshes)
      if (auto* file = std::get_if<MeshFile>(&m.source)) file->path = rebasePath(file->path, scene.base_dir, saved.base_dir);
    saved.environment.image = rebasePath(saved.environment.image, scene.base_dir, saved.base_dir);
  }
  for (size_t i = 0; i < saved.meshes.size(); ++i)
    if (const auto* file = std::get_if<MeshFile>(&saved.meshes[i].source))
      requireUtf8Path(file->path, "$.meshes[" + std::to_string(i) + "].source.file");
  requireUtf8Path(saved.environment.image, "$.environment.image");
  const std::string text = presetToText(saved);
  writeFileAtomically(path, [&](std::ostream& out) { out << text; });
  return saved;
}

std::shared_ptr<const TriangleMesh> loadSceneMesh(const Scene& scene, size_t index) {
  const SceneMesh& m = scene.meshes.at(index);
  try {
    if (const auto* file = std::get_if<MeshFile>(&m.source))
      return std::make_shared<TriangleMesh>(loadMeshFile(resolvePresetPath(scene, file->path)));
    return std::make_shared<TriangleMesh>(buildProceduralMesh(std::get<ProceduralMesh>(m.source)));
  } catch (const GlowError& e) {
    throw GlowError("$.meshes[" + std::to_string(index) + "].source: " + e.what());
  }
}

SceneGeometry loadSceneGeometry(const Scene& scene) {
  SceneGeometry geometry;
  for (size_t i = 0; i < scene.meshes.size(); ++i) geometry.meshes.push_back(loadSceneMesh(scene, i));
  return geometry;
}

LoadedScene loadScene(const std::string& presetPath) {
  LoadedScene loaded;
  loaded.scene = readPresetFile(presetPath);
  try {
    loaded.geometry = loadSceneGeometry(loaded.scene);
  } catch (const GlowError& e) {
    throw GlowError(presetPath + ": " + e.what());
  }
  return loaded;
}

}  // namespace glow
